"""The equipoise web service: routes, settings, storage, job queue, workers and exports."""
