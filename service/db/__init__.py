"""Storage: SQLAlchemy 2 models, engine and session, and the queries the service makes."""
