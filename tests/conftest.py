"""Suite-wide settings: a deterministic hypothesis profile, as scipy's conftest does."""

from hypothesis import HealthCheck, settings

settings.register_profile(
    "equipoise",
    derandomize=True,
    deadline=None,
    max_examples=60,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("equipoise")
