# openapi-python-client settings for clients/python (regenerate: python -m service.openapi_client).
project_name_override: equipoise-client
package_name_override: equipoise_client
# No ruff or other formatter after generating: the output then depends on the generator's
# version alone, so the staleness test compares like with like on any machine.
post_hooks: []
# Files are bytes: read them as application/octet-stream would be (response.content), not
# as text, which the generator would otherwise wrap in BytesIO(str) and fail.
content_type_overrides:
  image/svg+xml: application/octet-stream
  image/vnd.dxf: application/octet-stream
  text/csv: application/octet-stream
  model/step: application/octet-stream
  application/xml: application/octet-stream
