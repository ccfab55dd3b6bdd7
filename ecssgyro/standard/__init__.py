"""ECSS-E-ST-60-21C as data: the clause catalogue and the glossary.

``catalogue()`` gives every lettered requirement (and every numbered item that is a
requirement of its own) with who acts, its verbal form, its kind, the verification method the
standard names and the spec references that fulfil it; ``glossary()`` gives the terms of 3.2
and the abbreviations of 3.3. Both are read once from YAML packaged with this module.
"""

from ecssgyro.standard.loader import catalogue, glossary, load_catalogue, load_glossary
from ecssgyro.standard.model import (
    Abbreviation,
    Actor,
    Catalogue,
    CatalogueError,
    Clause,
    Form,
    Glossary,
    Kind,
    Method,
    Reference,
    Section,
    Term,
    parse_reference,
)

__all__ = [
    "Abbreviation",
    "Actor",
    "Catalogue",
    "CatalogueError",
    "Clause",
    "Form",
    "Glossary",
    "Kind",
    "Method",
    "Reference",
    "Section",
    "Term",
    "catalogue",
    "glossary",
    "load_catalogue",
    "load_glossary",
    "parse_reference",
]
