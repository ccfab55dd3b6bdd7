"""File formats, one module per name: ReqIF (import and export together), XLSX, CSV,
Markdown, HTML and PDF. Renderers lay out report views; they never compute."""
