// The compliance matrix (MatrixView, ecssgyro/report/matrix.py), A4 landscape. The view
// arrives as JSON in sys.inputs.data: every string in it is printed as text, never as markup.
#import "report.typ": report, verdict, banner, basis
#let data = json(bytes(sys.inputs.data))
#show: report.with(data.header)
#set page(flipped: true, margin: (x: 12mm, top: 20mm, bottom: 16mm))
#set text(size: 8pt)

// Verdict badges are report.typ's (the data sheet's colours); "-" marks a clause with no
// requirement.
#let badge(abbreviation) = if abbreviation == "-" {
  box(stroke: 0.4pt + luma(150), inset: (x: 2.5pt, y: 1.5pt), outset: (y: 1pt), radius: 1.5pt,
    text(size: 7pt, fill: luma(110), weight: "bold", abbreviation))
} else { verdict(abbreviation) }
#let muted(body) = text(fill: luma(95), body)
#let head(..cells) = table.header(..cells.pos().map(c => text(weight: "bold", c)))
#let soc = data.procurement
#let mark-fill = (disagrees: rgb("#b3261e"), waiver: rgb("#0b6770"))
#let mark(why, words) = if words != "" {
  let fill = mark-fill.at(why, default: none)
  box(fill: fill, stroke: if fill == none { 0.4pt + luma(120) } else { none },
    inset: (x: 2pt, y: 1pt), radius: 1.5pt,
    text(5.5pt, weight: "bold", tracking: -0.1pt, fill: if fill == none { luma(60) } else { white }, words))
}
// The supplier's declared answer: its badge, and a mark where it needs a look.
#let declared(cell) = if cell == none { muted[-] } else [
  #badge(if cell.answer == "open" { "-" } else { cell.answer })
  #if cell.mark != "" [ \ #mark(cell.agreement, cell.mark)]
  #if cell.requests != "" [ \ #muted(text(6.5pt, cell.requests))]
]
#let verdict-cell(row) = [#badge(row.abbreviation)#if row.waiver != "" [ \ #text(6.5pt, weight: "bold", fill: rgb("#0b6770"), row.waiver)]]
#let evidence(row) = if row.evidence.len() == 0 { muted[none] } else {
  stack(dir: ttb, spacing: 2pt, ..row.evidence.map(item => text(6.5pt)[#item.short_name #muted(item.reference)]))
}

#text(8pt, fill: luma(90))[Compliance matrix]
#v(-0.8em)
= #data.header.document_id issue #data.header.issue
#v(0.3em)
#for warning in data.banners { banner(warning) }

#grid(
  columns: (1fr, 1fr),
  column-gutter: 8mm,
  table(
    columns: (28mm, 1fr),
    stroke: none,
    inset: (x: 0pt, y: 2pt),
    ..data.sources.map(entry => ([*#entry.label*], stack(dir: ttb, spacing: 3pt, ..entry.lines.map(l => [#l])))).flatten(),
  ),
  [
    *Requirements by verdict* (#data.requirements.len() requirements)
    #v(0.2em)
    #table(
      columns: data.counts.len(),
      align: center,
      ..data.counts.map(c => [#badge(c.abbreviation) #c.words]),
      ..data.counts.map(c => text(12pt, weight: "bold", str(c.count))),
    )
    *Clauses by status* (#data.clauses.len() clauses)
    #v(0.2em)
    #table(
      columns: data.clause_counts.len(),
      align: center,
      ..data.clause_counts.map(c => [#badge(c.abbreviation)]),
      ..data.clause_counts.map(c => str(c.count)),
    )
  ],
)

#if data.signoff.len() > 0 {
  [*Sign-off*]
  table(
    columns: (28mm, 1fr),
    stroke: none,
    inset: (x: 0pt, y: 2pt),
    ..data.signoff.map(entry => ([*#entry.label*], stack(dir: ttb, spacing: 3pt, ..entry.lines.map(l => [#l])))).flatten(),
  )
}

== Open items (#data.open_items.len())
#if data.open_items.len() == 0 [No open items: every requirement is compliant or not applicable.] else {
  table(
    columns: (12mm, 30mm, 60mm, 20mm, 1fr),
    head[Verdict][Requirement][Title][Clause][Why],
    ..data.open_items.map(r => (badge(r.abbreviation), r.id, r.title, r.clause, text(7.5pt, r.justification))).flatten(),
  )
}

#if soc != none {
  pagebreak()
  [== Statement of compliance: declared against verified]
  table(
    columns: (50mm, 1fr),
    stroke: none,
    inset: (x: 0pt, y: 2pt),
    ..(soc.sources + soc.tallies).map(entry => ([*#entry.label*], stack(dir: ttb, spacing: 3pt, ..entry.lines.map(l => [#l])))).flatten(),
  )
  [=== Items that need a look (#soc.attention.len())]
  if soc.attention.len() == 0 [None: every declared answer agrees with its verdict.] else {
    table(
      columns: (30mm, 40mm, 1fr),
      head[Item][Why][Detail],
      ..soc.attention.map(a => (a.item, mark(a.why, a.kind), text(7.5pt, a.note))).flatten(),
    )
  }
  [=== Requests for deviation and waiver (#soc.requests.len())]
  if soc.requests.len() > 0 {
    table(
      columns: (16mm, 15mm, 28mm, 35mm, 1fr, 38mm, 50mm),
      head[Request][Kind][Affects][Requested][Justification][Decision][Effect in the roll-up],
      ..soc.requests.map(r => (r.id, r.kind, r.items, text(7.5pt, r.requested), text(7pt, r.justification), text(7.5pt, r.decision), text(7.5pt, r.effect))).flatten(),
    )
  }
}

#pagebreak()
== Compliance matrix by clause
#let with-soc = soc != none
#let matrix-columns = if with-soc {
  (44mm, 14mm, 29mm, 9mm, 23mm, 17mm, 20mm, 15mm, 12mm, 1fr, 38mm)
} else { (52mm, 15mm, 31mm, 10mm, 25mm, 18mm, 22mm, 12mm, 1fr, 42mm) }
#let width = matrix-columns.len()
#table(
  columns: matrix-columns,
  if with-soc {
    head[Clause][Tailoring][Requirement][Meth.][#data.value_heading][Limit][Margin][Decl.][Verif.][Justification][Evidence]
  } else {
    head[Clause][Tailoring][Requirement][Meth.][#data.value_heading][Limit][Margin][Verd.][Justification][Evidence]
  },
  ..data.clauses.enumerate().map(((index, clause)) => {
    let span = calc.max(clause.requirements.len(), 1)
    let group-row = if index == 0 or data.clauses.at(index - 1).group != clause.group {
      let group = data.groups.find(g => g.key == clause.group)
      // a subheader: never left alone at the foot of a page, repeated on the next one
      (table.header(level: 2, table.cell(colspan: width, fill: luma(232))[*#clause.group #group.heading*]),)
    } else { () }
    let clause-cell = table.cell(rowspan: span)[
      #badge(clause.abbreviation) *#clause.id* #clause.title
      #muted(text(7pt, clause.actor + if clause.owner != "" { "; owner: " + clause.owner } else { "" }))
      #if clause.uncovered { box(fill: rgb("#fde7cf"), inset: 1.5pt, text(6.5pt, weight: "bold")[no requirement]) }
    ]
    let tailoring-cell = table.cell(rowspan: span)[#text(7pt, clause.tailoring) #if clause.note != "" { muted(text(7pt, clause.note)) }]
    if clause.requirements.len() == 0 and clause.declared != none {
      (..group-row, clause-cell, tailoring-cell,
        table.cell(colspan: 5, muted[no requirement: closed through the statement of compliance]),
        declared(clause.declared), verdict-cell((abbreviation: clause.abbreviation, waiver: clause.waiver)),
        text(7pt, clause.note), evidence(clause))
    } else if clause.requirements.len() == 0 {
      (..group-row, clause-cell, tailoring-cell, table.cell(colspan: width - 2, muted[no requirement traces to this clause]))
    } else {
      (..group-row, clause-cell, tailoring-cell, ..clause.requirements.enumerate().map(((i, r)) => (
        [*#r.id* \ #r.title],
        r.methods_short,
        [#r.measured #if r.basis != "" [\ #basis(r.basis, r.simulated)] #if r.axes.len() > 0 [\ #text(6.5pt)[#r.axes.map(a => [#a.axis: #a.measured #a.abbreviation#if a.deciding [ (decides)]]).join([; ])]]],
        r.limit,
        r.margin,
        ..if with-soc { (declared(r.declared),) } else { () },
        verdict-cell(r),
        text(7pt, r.justification),
        evidence(r),
      )).flatten())
    }
  }).flatten(),
)
#text(7pt, fill: luma(90))[#for entry in data.legend [*#entry.label:* #entry.lines.join(" ") \ ]]

#if data.figures.len() > 0 {
  pagebreak()
  [== Plots]
  grid(
    columns: (1fr, 1fr),
    column-gutter: 6mm,
    row-gutter: 5mm,
    ..data.figures.map(f => block(breakable: false)[
      #image(f.image.name, width: 100%)
      #text(7.5pt)[*#f.requirement_id* #f.title. #f.caption]
    ]),
  )
}

#pagebreak()
== Verification control document
#table(
  columns: (30mm, 60mm, 20mm, 7mm, 7mm, 7mm, 7mm, 18mm, 15mm, 12mm, 1fr),
  head[Requirement][Title][Clause][T][A][R][I][Compliance][Close-out][Verdict][Evidence],
  ..data.requirements.map(r => {
    let methods = r.methods.split(", ")
    (r.id, r.title, r.clause,
     ..("test", "analysis", "review-of-design", "inspection").map(m => if m in methods [x] else []),
     r.compliance, r.close_out, badge(r.abbreviation), evidence(r))
  }).flatten(),
)

== Traceability: requirement to clause
#table(
  columns: (32mm, 70mm, 22mm, 1fr, 28mm, 12mm),
  head[Requirement][Title][Clause][Clause title][Method][Verdict],
  ..data.requirements.map(r => (
    r.id, r.title, r.clause,
    if r.clause_known [#r.clause_title] else { text(fill: rgb("#8b0000"), weight: "bold", r.clause_title) },
    r.methods, badge(r.abbreviation),
  )).flatten(),
)

=== Requirements that trace to no clause of the standard (#data.orphans.len())
#if data.orphans.len() == 0 [None: every requirement traces to a clause of the standard.] else {
  for r in data.orphans [- *#r.id* #r.title: clause #r.clause is not in the catalogue \ ]
}

=== Customer-specified clauses with no requirement (#data.uncovered.len())
#muted[The spec may still fill some of them through its other fields; `ecssgyro check` judges that completeness.]
#if data.uncovered.len() > 0 {
  table(
    columns: (24mm, 1fr, 20mm, 40mm),
    head[Clause][Title][Group][Tailoring],
    ..data.uncovered.map(c => (c.id, c.title, c.group, c.tailoring)).flatten(),
  )
}
