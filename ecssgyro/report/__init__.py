"""Report views and renderers."""

#: The formats of the compliance report; named here so that the CLI can offer them without
#: loading the renderers.
COMPLIANCE_FORMATS = ("html", "pdf", "xlsx", "csv", "md")
