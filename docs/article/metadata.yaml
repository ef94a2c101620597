title: '[¬Re] Response Regimes in Equivalent Mechanical Model of Moderately Nonlinear Liquid Sloshing'
authors:
- name: sloshrom developers
  affiliations: 1
  orcid: null
  email: null
affiliations:
- code: 1
  name: The sloshrom project
code:
- type: git repository
  link: null
  doi: null
  swh: null
  commit: 0000aff3e918287d24b1a32ed443325cf6d8769f
data:
- type: none
  link: null
  doi: null
contributors:
- name: null
  orcid: null
  role: editor
- name: null
  orcid: null
  role: reviewer
review:
- name: null
  url: null
replication:
- cite: M. Farid and O. V. Gendelman, Response Regimes in Equivalent Mechanical Model of Moderately Nonlinear
    Liquid Sloshing, Faculty of Mechanical Engineering, Technion – Israel Institute of Technology.
- bib: farid-gendelman
- url: null
- doi: null
keywords: liquid sloshing, equivalent mechanical model, nonlinear energy sink, strongly modulated response,
  averaging, bifurcation analysis
language: Python, Typst
domain: Nonlinear dynamics, mechanical vibrations
type: Replication
contribution: Every figure, number and verdict recomputed from one model library by a Snakemake workflow
article:
  number: null
  doi: null
  url: null
journal:
  name: ReScience C
  issn: null
  volume: null
  issue: null
