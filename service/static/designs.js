// The key's designs, newest first, a page at a time (GET /v1/designs, `cursor` from the
// previous page's `next_cursor`): open one, post it again, or delete it.

import { ApiError, del, get } from "./api.js";
import { h } from "./dom.js";

const PAGE = 10;


const when = (iso) => {
  const d = new Date(iso);
  return Number.isNaN(d.getTime()) ? iso : d.toLocaleString(undefined, { dateStyle: "short", timeStyle: "medium" });
};

export class DesignList {
  /** hooks: open(design), repost(design) — each gets the full design. */
  constructor(container, hooks) {
    this.container = container;
    this.hooks = hooks;
    this.rows = [];
    this.next = null;
    this.body = h("tbody");
    this.message = h("p", { class: "muted", role: "status" });
    this.moreButton = h("button", { type: "button", id: "designs-more", text: "Older designs", hidden: true,
      onclick: () => this.load(this.next) });
    const refresh = h("button", { type: "button", id: "designs-refresh", class: "small", text: "Refresh",
      onclick: () => this.refresh() });
    const tableEl = h("table", { id: "designs-table" },
      h("caption", { class: "visually-hidden", text: "Your designs, newest first" }),
      h("thead", {}, h("tr", {}, ["Name", "Type", "Status", "Created", "Actions"].map((t) => h("th", { scope: "col", text: t })))),
      this.body);
    container.replaceChildren(h("div", { class: "list-head" }, refresh), this.message,
      h("div", { class: "scroll", tabindex: "0", role: "region", "aria-label": "Your designs" }, tableEl), this.moreButton);
  }

  refresh() {
    this.rows = [];
    this.body.replaceChildren();
    return this.load(null);
  }

  async load(cursor) {
    const params = new URLSearchParams({ limit: String(PAGE) });
    if (cursor) params.set("cursor", cursor);
    try {
      const page = await get(`/v1/designs?${params}`);
      this.next = page.next_cursor;
      for (const d of page.data) this.body.append(this.row(d));
      this.rows.push(...page.data);
      this.moreButton.hidden = !this.next;
      this.message.textContent = this.rows.length ? "" : "No designs yet: post one above.";
    } catch (err) {
      this.moreButton.hidden = true;
      this.message.textContent = err instanceof ApiError && err.status === 401
        ? "This service needs an API key: enter it at the top of the page." : `Could not list designs: ${err.message}`;
    }
  }

  row(d) {
    const status = d.status === "succeeded" ? (d.feasible === false ? "succeeded, not feasible" : "succeeded") : d.status;
    const full = async () => get(d.links.self);
    const tr = h("tr", { "data-id": d.id });
    const act = (text, label, fn) => h("button", { type: "button", class: "small", text, "aria-label": `${label} ${d.name}`,
      onclick: async () => {
        try { await fn(); } catch (err) { this.message.textContent = `${label} failed: ${err.message}`; }
      } });
    tr.append(
      h("td", { text: d.name }), h("td", {}, h("code", { text: d.type })),
      h("td", { class: `status-${d.status}`, text: status }), h("td", { text: when(d.created_at) }),
      h("td", { class: "actions" },
        act("Open", "Open", async () => this.hooks.open(await full())),
        act("Post again", "Post again", async () => this.hooks.repost(await full())),
        ["queued", "running"].includes(d.status)
          ? act("Cancel", "Cancel", async () => {
            const after = await del(d.links.self);
            tr.replaceWith(this.row(after || { ...d, status: "cancelled" }));
          })
          : act("Delete", "Delete", async () => {
            await del(d.links.self);
            tr.remove();
            this.rows = this.rows.filter((x) => x.id !== d.id);
            this.message.textContent = `Deleted “${d.name}”.`;
          })),
    );
    return tr;
  }
}
