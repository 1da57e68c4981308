"""Design a pulley through the generated client: post, follow its events, read, download.

pip install clients/python && python examples/client_sample.py http://127.0.0.1:8000
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from equipoise_client import Client
from equipoise_client.api.designs import create_design, get_design
from equipoise_client.api.files import get_design_file
from equipoise_client.events import follow
from equipoise_client.models import DesignCreate, DesignPulley, ProblemDetail, PulleyResult

EXAMPLE = Path(__file__).with_name("pulley-endo2010-inverted.json")


def main(base_url: str, out: Path) -> None:
    client = Client(base_url=base_url, raise_on_unexpected_status=True)
    body = DesignCreate.from_dict(json.loads(EXAMPLE.read_text()))
    posted = create_design.sync(client=client, body=body)
    if isinstance(posted, ProblemDetail) or not isinstance(posted, DesignPulley):
        raise SystemExit(f"refused: {posted}")
    for event in follow(client, posted.id):  # progress events, then the final status
        print(f"event {event.event}: {event.data['status']}", event.data.get("stage") or "")
    design = get_design.sync(posted.id, client=client)
    if not isinstance(design, DesignPulley) or not isinstance(design.result, PulleyResult):
        raise SystemExit(f"no pulley result: {design}")
    result = design.result  # typed fields, not a dict
    print(
        f"{design.status}: feasible={result.feasible}, {len(result.pitch_curve)} points, "
        f"largest radius {result.max_radius} m"
    )
    dxf = get_design_file.sync_detailed(design.id, "profile.dxf", client=client)
    out.write_bytes(dxf.content)
    print(f"wrote {out} ({len(dxf.content)} bytes, {dxf.headers['content-type']})")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8000", Path("profile.dxf"))
