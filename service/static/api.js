// The service's HTTP API as the page uses it: one place that adds the API key and turns
// RFC 9457 problem+json answers into errors the page can show at the fields they name.

const KEY_STORAGE = "equipoise.api_key";

export function apiKey() {
  try { return localStorage.getItem(KEY_STORAGE) || ""; } catch { return ""; }
}

export function setApiKey(value) {
  try {
    if (value) localStorage.setItem(KEY_STORAGE, value); else localStorage.removeItem(KEY_STORAGE);
  } catch { /* storage refused (private mode): the key lasts for this page only */ }
  sessionKey = value;
}

let sessionKey = apiKey();

export function authHeaders(extra = {}) {
  const headers = { ...extra };
  if (sessionKey) headers.Authorization = "Bearer " + sessionKey.trim();
  return headers;
}

/** An answer that was not 2xx, with the problem+json body when there was one. */
export class ApiError extends Error {
  constructor(status, problem) {
    const text = problem && (problem.detail || problem.title);
    super(text || `HTTP ${status}`);
    this.status = status;
    this.problem = problem || { status, title: `HTTP ${status}` };
    this.fieldErrors = Array.isArray(this.problem.errors) ? this.problem.errors : [];
  }
}

async function body(response) {
  if (response.status === 204) return null;
  const text = await response.text();
  if (!text) return null;
  try { return JSON.parse(text); } catch { return { title: text.slice(0, 300) }; }
}

export async function request(method, url, { json, signal, headers } = {}) {
  const init = { method, signal, headers: authHeaders(headers) };
  if (json !== undefined) {
    init.headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(json);
  }
  let response;
  try {
    response = await fetch(url, init);
  } catch (err) {
    if (err.name === "AbortError") throw err;
    throw new ApiError(0, { title: "The service did not answer", detail: String(err.message || err) });
  }
  const data = await body(response);
  if (!response.ok) throw new ApiError(response.status, data);
  return data;
}

export const get = (url, opts) => request("GET", url, opts);
export const post = (url, json, opts) => request("POST", url, { ...opts, json });
export const del = (url, opts) => request("DELETE", url, opts);

/** A file of a design as a Blob (fetched with the key, which a plain link cannot send). */
export async function fileBlob(url) {
  const response = await fetch(url, { headers: authHeaders() });
  if (!response.ok) throw new ApiError(response.status, await body(response));
  return response.blob();
}
