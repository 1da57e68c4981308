"""create_app(settings): routers, problem+json handlers, and a lifespan that migrates
the database and starts the job queue.

The app's engine and sessionmaker are the process's (``app.state.engine``,
``app.state.sessionmaker``); the queue is handed the same sessionmaker.
"""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.gzip import GZipMiddleware
from sqlalchemy.orm import Session, sessionmaker

from schemas.designs import build_design_create
from service.api import errors
from service.api.limits import BodySizeLimit
from service.api.routes import catalogues as catalogues_routes
from service.api.routes import designs as designs_routes
from service.api.routes import files as files_routes
from service.api.routes import meta as meta_routes
from service.api.routes import page as page_routes
from service.api.shedding import LoadShedding
from service.db.migrate import upgrade
from service.db.session import make_engine, make_sessionmaker
from service.jobs.queue import JobQueue
from service.settings import Settings, get_settings
from solvers.registry import registry

log = logging.getLogger("equipoise")


def make_queue(settings: Settings, factory: sessionmaker[Session]) -> JobQueue:
    """The queue backend the settings name, on the app's sessions."""
    if settings.queue == "inline":
        from service.jobs.inline import InlineQueue

        return InlineQueue(settings, factory)
    if settings.queue == "dramatiq":
        from service.jobs.dramatiq import DramatiqQueue

        return DramatiqQueue(settings, factory)
    from service.jobs.local import LocalQueue

    return LocalQueue(settings, factory)


def create_app(settings: Settings | None = None) -> FastAPI:
    """The FastAPI application for ``settings`` (default: from the environment)."""
    settings = settings or get_settings()
    engine = make_engine(settings.database_url)
    factory = make_sessionmaker(engine)
    solvers = registry()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        upgrade(engine)
        app.state.queue = make_queue(settings, factory)
        app.state.queue.start()
        try:
            yield
        finally:
            app.state.queue.stop()
            engine.dispose()

    app = FastAPI(
        title="equipoise",
        version="0.1.0",
        summary="Spring-based gravity balancing, designed and verified.",
        description="Post a mechanism to `/v1/designs`; fetch the design, its verification "
        "and CAD files. Units are SI; angles are degrees in fields ending `_deg`.",
        lifespan=lifespan,
    )
    app.state.settings = settings
    app.state.engine = engine
    app.state.sessionmaker = factory
    design_create = build_design_create([s.problem for s in solvers.values()])
    app.include_router(designs_routes.build_router(design_create))
    app.include_router(files_routes.router)
    app.include_router(catalogues_routes.router)
    app.include_router(meta_routes.router)
    app.include_router(page_routes.router)
    errors.install(app)
    app.add_middleware(BodySizeLimit, max_bytes=settings.max_body_bytes)
    app.add_middleware(GZipMiddleware, minimum_size=4096)  # results and files compress ~5x
    app.add_middleware(LoadShedding, max_in_flight=settings.max_in_flight)  # outermost
    return app
