# openapi-python-client settings for clients/python (regenerate: python -m service.openapi_client).
project_name_override: equipoise-client
package_name_override: equipoise_client
# No ruff or other formatter after generating: the output then depends on the generator's
# version alone, so the staleness test compares like with like on any machine.
post_hooks: []
