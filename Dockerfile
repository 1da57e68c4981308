# equipoise: the design service on the embedded default (SQLite file, local workers).
#   docker build -t equipoise .
#   docker run -p 8000:8000 -v equipoise-data:/data -e EQUIPOISE_AUTH=true equipoise
# Listening on 0.0.0.0 requires API keys: create one first with
#   docker run --rm -v equipoise-data:/data equipoise equipoise keys create me
# Settings (all optional): EQUIPOISE_DATABASE_URL (default sqlite:////data/equipoise.db;
# postgresql+psycopg://user@host/db for a team), EQUIPOISE_WORKERS, EQUIPOISE_TIME_LIMIT_S,
# EQUIPOISE_QUEUE (local | dramatiq) and EQUIPOISE_REDIS_URL.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    MPLCONFIGDIR=/tmp/matplotlib \
    EQUIPOISE_DATABASE_URL=sqlite:////data/equipoise.db \
    EQUIPOISE_EXAMPLES_DIR=/app/examples \
    EQUIPOISE_HOST=0.0.0.0 \
    EQUIPOISE_PORT=8000

WORKDIR /app
COPY pyproject.toml README.md ./
COPY schemas ./schemas
COPY solvers ./solvers
COPY service ./service
COPY migrations ./migrations
# The example requests the page at / offers (GET /v1/examples).
COPY examples ./examples
RUN pip install . && useradd --create-home --uid 10001 equipoise \
    && mkdir -p /data && chown equipoise:equipoise /data

USER equipoise
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s CMD python -c "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/healthz').status != 200)"
CMD ["equipoise", "serve"]
