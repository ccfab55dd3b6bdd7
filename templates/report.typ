// Page set-up shared by every PDF report: A4, the document id and issue in the header,
// "Page n of N" in the footer. `header` is the Header view (see ecssgyro/report/views.py).
#let report(header, body) = {
  set document(title: header.report_title + " - " + header.document_id, author: header.generator)
  set text(font: "Libertinus Serif", size: 9.5pt, lang: "en")
  set par(justify: false, leading: 0.55em)
  set page(
    paper: "a4",
    margin: (x: 16mm, top: 22mm, bottom: 18mm),
    header: {
      set text(8pt, fill: luma(80))
      grid(
        columns: (1fr, auto),
        [#header.document_id #h(0.4em) issue #header.issue#if header.date != "" [ #h(0.4em) #header.date]],
        header.report_title,
      )
      v(-0.5em)
      line(length: 100%, stroke: 0.4pt + luma(150))
    },
    footer: context {
      set text(8pt, fill: luma(80))
      grid(
        columns: (1fr, auto),
        [#header.generator#if header.title != "" [ #h(0.3em)·#h(0.3em) #header.title]],
        [Page #counter(page).display() of #counter(page).final().first()],
      )
    },
  )
  set table(stroke: 0.4pt + luma(170), inset: (x: 4pt, y: 3pt))
  show heading.where(level: 1): set text(15pt)
  show heading.where(level: 2): it => block(above: 1.1em, below: 0.6em, text(11pt, it.body))
  body
}

// Lines of an Entry view stacked in one cell.
#let lines(entry) = stack(dir: ttb, spacing: 0.35em, ..entry.lines.map(line => [#line]))

// A verdict's short form (C, PC, NC, NA, NV, TBS) as a coloured badge; nothing for "".
#let verdict-colours = (
  C: rgb("#1b7f3b"),
  PC: rgb("#a15f00"),
  NC: rgb("#b3261e"),
  NA: rgb("#6e6e6e"),
  NV: rgb("#55657a"),
  TBS: rgb("#6a4c93"),
  CW: rgb("#0b6770"),
)
#let verdict(short) = if short != "" {
  box(
    fill: verdict-colours.at(short, default: luma(110)),
    inset: (x: 2.5pt, y: 1.5pt),
    outset: (y: 1pt),
    radius: 1.5pt,
    text(fill: white, size: 7pt, weight: "bold", short),
  )
}

// What a value is ("simulated, BOL"): small, and marked when it is not a measurement.
#let simulated-ink = rgb("#8a3b00")
#let warning-ink = rgb("#6b2400")
#let warning-paper = rgb("#fff1e0")
#let warning-rule = rgb("#e08a3c")
#let basis(text-of, simulated) = if text-of != "" {
  text(6.5pt, fill: if simulated { simulated-ink } else { luma(95) },
    weight: if simulated { "bold" } else { "regular" }, text-of)
}

// A warning about the evidence (simulated units, an ensemble shortfall), above the values.
#let banner(body) = block(width: 100%, fill: warning-paper, stroke: 1.2pt + warning-rule,
  inset: 5pt, radius: 2pt, text(8.5pt, weight: "bold", fill: warning-ink, body))

// A measured value (a MeasuredValue view, or none) with its verdict badge and what it is.
#let measured(value) = if value != none [#text(8.5pt, value.text) #verdict(value.verdict)#if value.basis != "" [ \ #basis(value.basis, value.simulated)]#if value.per_axis.len() > 0 [ \ #text(7pt)[per axis: #value.per_axis.join("; ")]]]
