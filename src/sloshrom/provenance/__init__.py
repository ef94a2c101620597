"""Provenance of the workflow's outputs: the manifest paper_figures/MANIFEST.json (:mod:`.manifest`)
and its check by rebuilding (:mod:`.verify`).
"""
