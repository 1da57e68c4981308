"""GET /v1/designs/{id}/files/{name}: SVG, DXF, CSV, STEP and MJCF of a succeeded design."""

from __future__ import annotations

from fastapi import APIRouter, Path, Response

from service import designs
from service.api.deps import OwnedDesign
from service.api.routes.designs import ERRORS
from service.files import MEDIA_TYPES

router = APIRouter(prefix="/v1/designs", tags=["files"])


@router.get("/{design_id}/files/{name}", responses={
    200: {"content": {media: {"schema": {"type": "string", "format": "binary"}}
                      for media in MEDIA_TYPES.values()},
          "description": "The file: SVG, DXF (mm), CSV, STEP (mm) or MJCF (XML)."},
    **ERRORS,
}, response_class=Response)
def get_design_file(design: OwnedDesign,
                    name: str = Path(max_length=100, pattern=r"^[A-Za-z0-9_.-]+$")) -> Response:
    """Render one of the design's files (names are listed in the design's `links.files`)."""
    file = designs.render_file(design, name)
    return Response(file.content, media_type=file.media_type,
                    headers={"Content-Disposition": f'inline; filename="{design.id}-{name}"'})
