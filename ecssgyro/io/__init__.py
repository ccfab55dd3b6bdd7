"""File formats, one module per name: ReqIF (import and export together), XLSX, CSV,
Markdown, HTML and PDF, and the findings of `check` (text, JSON, SARIF, JUnit). Renderers lay
out report views; they never compute."""
