// The Annex B data sheet (Figure B-1). The DatasheetView arrives as JSON in sys.inputs.data:
// every string in it is printed as text, never evaluated as markup.
#import "report.typ": report, lines, banner, measured as measured-value
#let data = json(bytes(sys.inputs.data))
#show: report.with(data.header)

#grid(
  columns: (1fr, auto),
  align: (left + horizon, right + horizon),
  [
    #text(8pt, fill: luma(90))[Detailed data sheet]
    #v(-0.6em)
    = #data.name
    #text(10pt)[#data.supplier]
  ],
  if data.logo != none { image(data.logo.name, height: 14mm) },
)

#grid(
  columns: (1fr, 58mm),
  column-gutter: 6mm,
  table(
    columns: (38mm, 1fr),
    stroke: none,
    inset: (x: 0pt, y: 2.5pt),
    ..data.identity.map(entry => ([*#entry.label*], lines(entry))).flatten(),
  ),
  if data.photograph != none {
    image(data.photograph.name, width: 100%)
  } else {
    rect(width: 100%, height: 42mm, stroke: 0.5pt + luma(150), fill: luma(245))[
      #set align(center + horizon)
      #text(fill: luma(110))[photograph of the unit\ not supplied]
    ]
  },
)

#for warning in data.banners { banner(warning) }

== #data.performance_title
#text(9pt, data.eol_life + "; " + data.eol_temperature + ".")

#let measured = data.has_measured
#table(
  columns: if measured {
    (19mm, 1fr, 33mm, 30mm, 33mm, 24mm)
  } else {
    (19mm, 1fr, 35mm, 42mm, 24mm)
  },
  table.header(
    ..([Line], [What], [Specified], ..if measured { ([#data.measured_heading],) } else { () },
      [Conditions], [Requirement]).map(cell => text(weight: "bold", cell)),
  ),
  ..data.groups.map(group => (
    table.header(level: 2, table.cell(colspan: if measured { 6 } else { 5 }, fill: luma(232))[*#group.name*]),
    ..group.rows.map(row => (
      row.item,
      row.detail,
      [#row.specified#if row.life != "" [ \ #text(7pt, weight: "bold", fill: luma(90), row.life)]],
      ..if measured { (measured-value(row.measured),) } else { () },
      text(8.5pt, row.conditions),
      text(8.5pt)[#row.requirement_id \ #text(fill: luma(90), row.clause)],
    )).flatten(),
  )).flatten(),
)

== Special features
#table(
  columns: (48mm, 1fr),
  ..data.features.map(entry => ([*#entry.label*], lines(entry))).flatten(),
)

#v(0.5em)
#set text(8pt, fill: luma(90))
#for note in data.notes [#note \ ]
