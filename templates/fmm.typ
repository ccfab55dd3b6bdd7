// The FMM description of Annex A (FmmDocView, ecssgyro/report/fmm_doc.py). The view arrives
// as JSON in sys.inputs.data: every string in it is printed as text, never as markup.
#import "report.typ": report
#let data = json(bytes(sys.inputs.data))
#show: report.with(data.header)
#set heading(numbering: none)

// A dotted parameter name may break after a dot or an underscore instead of running into
// the next column.
#let breakable(name) = name.replace(".", ".\u{200B}").replace("_", "_\u{200B}")
#let head(..cells) = table.header(..cells.pos().map(c => text(weight: "bold", c)))
#let entries(items) = table(
  columns: (40mm, 1fr),
  stroke: none,
  inset: (x: 0pt, y: 2.5pt),
  ..items.map(e => ([*#e.label*], [#e.lines.join("; ")])).flatten(),
)
#let terms(rows, a, b, c, widths: (22mm, 45mm, 1fr)) = table(
  columns: widths,
  head(a, b, c),
  ..rows.map(r => (r.key, r.term, r.definition)).flatten(),
)

#text(8pt, fill: luma(90))[Functional and performance mathematical model: description (ECSS-E-ST-60-21C Annex A)]
#v(-0.6em)
= #data.model_name
#text(9pt)[#data.header.document_id issue #data.header.issue]

== 1 Introduction
*Purpose and content.* #for line in data.purpose [#line ]

*Assumptions and constraints.*
#for line in data.assumptions [- #line
]
*Validation status (5.5c, 5.5i).*
#for line in data.validation [- #line
]
*Status and limitations.*
#for line in data.limitations [- #line
]

== 2 Applicable and reference documents
#entries(data.documents)

== 3 Definitions and abbreviations
The terms of ECSS-E-ST-60-21C clause 3 apply, in the glossary of ECSS-S-ST-00-01 otherwise; the definitions below are ours.

#terms(data.terms, [Clause], [Term], [Definition])
#v(0.5em)
#table(
  columns: (22mm, 1fr),
  head[Abbreviation][Meaning],
  ..data.abbreviations.map(r => (r.key, r.definition)).flatten(),
)
#v(0.5em)
*Variables of the model (naming convention, 5.5h)*
#terms(data.variables, [Variable], [SI unit], [Meaning], widths: (32mm, 14mm, 1fr))

== 4 Functional and performance mathematical model
=== 4a From the true rate to the outputs
#table(
  columns: (6mm, 22mm, 34mm, 1fr, 30mm),
  head[\#][Clause][Stage][What the model does][Parameters],
  ..data.chain.map(s => (str(s.number), s.clause, [*#s.stage*], s.description, text(8pt, s.parameters))).flatten(),
)

=== 4b, 4c Outputs
#entries(data.outputs)

=== 4d Parameters (nominal and worst case, 5.5g)
#table(
  columns: (52mm, 26mm, 24mm, 28mm, 1fr),
  head[Parameter][Nominal][Worst case][Spread (1 sigma)][Meaning],
  ..data.parameters.map(g => (
    table.header(level: 2, table.cell(colspan: 5, fill: luma(232))[*#g.name*]),
    ..g.rows.map(r => (text(8pt, breakable(r.name)), r.nominal, r.worst_case, r.spread, text(8pt, r.description))).flatten(),
  )).flatten(),
)

=== 4e Modelling constraints and implementation
#for line in data.constraints [- #line
]

=== 4f Expected outputs
#entries(data.profile)
#for f in data.figures {
  figure(image(f.image.name, width: 92%), caption: text(8pt, f.caption))
}
#table(
  columns: data.expected.columns.len(),
  head(..data.expected.columns),
  ..data.expected.rows.flatten(),
)

== 5 Software tools
#entries(data.tools)

== 6 Files
#table(
  columns: (44mm, 40mm, 1fr),
  head[File][Role][SHA-256],
  ..data.files.map(f => (f.name, f.role, text(5.8pt, font: "DejaVu Sans Mono", f.sha256))).flatten(),
)
The model sources are the listed modules of the ecssgyro package of the version in section 5; their listings are delivered as those files.
