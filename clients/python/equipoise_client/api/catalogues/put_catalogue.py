from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.catalogue_create import CatalogueCreate
from ...models.catalogue_public import CataloguePublic
from ...models.problem_detail import ProblemDetail
from typing import cast



def _get_kwargs(
    name: str,
    *,
    body: CatalogueCreate,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "put",
        "url": "/v1/catalogues/{name}".format(name=quote(str(name), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> CataloguePublic | ProblemDetail | None:
    if response.status_code == 200:
        response_200 = CataloguePublic.from_dict(response.json())



        return response_200

    if response.status_code == 201:
        response_201 = CataloguePublic.from_dict(response.json())



        return response_201

    if response.status_code == 400:
        response_400 = ProblemDetail.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = ProblemDetail.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = ProblemDetail.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = ProblemDetail.from_dict(response.json())



        return response_404

    if response.status_code == 413:
        response_413 = ProblemDetail.from_dict(response.json())



        return response_413

    if response.status_code == 422:
        response_422 = ProblemDetail.from_dict(response.json())



        return response_422

    if response.status_code == 500:
        response_500 = ProblemDetail.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = ProblemDetail.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[CataloguePublic | ProblemDetail]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    body: CatalogueCreate,

) -> Response[CataloguePublic | ProblemDetail]:
    """ Put Catalogue

     Store (201) or replace (200) a catalogue of this key; rows are checked like a request's.

    Args:
        name (str): The name problems refer to (`catalogue.name`).
        body (CatalogueCreate): ``PUT /v1/catalogues/{name}``: the rows as CSV (units in the
            header) or as JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CataloguePublic | ProblemDetail]
     """


    kwargs = _get_kwargs(
        name=name,
body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    body: CatalogueCreate,

) -> CataloguePublic | ProblemDetail | None:
    """ Put Catalogue

     Store (201) or replace (200) a catalogue of this key; rows are checked like a request's.

    Args:
        name (str): The name problems refer to (`catalogue.name`).
        body (CatalogueCreate): ``PUT /v1/catalogues/{name}``: the rows as CSV (units in the
            header) or as JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CataloguePublic | ProblemDetail
     """


    return sync_detailed(
        name=name,
client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    body: CatalogueCreate,

) -> Response[CataloguePublic | ProblemDetail]:
    """ Put Catalogue

     Store (201) or replace (200) a catalogue of this key; rows are checked like a request's.

    Args:
        name (str): The name problems refer to (`catalogue.name`).
        body (CatalogueCreate): ``PUT /v1/catalogues/{name}``: the rows as CSV (units in the
            header) or as JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CataloguePublic | ProblemDetail]
     """


    kwargs = _get_kwargs(
        name=name,
body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    name: str,
    *,
    client: AuthenticatedClient | Client,
    body: CatalogueCreate,

) -> CataloguePublic | ProblemDetail | None:
    """ Put Catalogue

     Store (201) or replace (200) a catalogue of this key; rows are checked like a request's.

    Args:
        name (str): The name problems refer to (`catalogue.name`).
        body (CatalogueCreate): ``PUT /v1/catalogues/{name}``: the rows as CSV (units in the
            header) or as JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CataloguePublic | ProblemDetail
     """


    return (await asyncio_detailed(
        name=name,
client=client,
body=body,

    )).parsed
