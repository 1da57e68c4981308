"""The baseline: a bare FastAPI endpoint, served by uvicorn like the service.

``python -m tests.benchmarks.bare_app PORT``
"""

import sys

import uvicorn
from fastapi import FastAPI

app = FastAPI()


@app.get("/ping")
def ping() -> dict[str, str]:
    return {"status": "ok"}


if __name__ == "__main__":
    uvicorn.run(app, host="127.0.0.1", port=int(sys.argv[1]), log_level="warning")
