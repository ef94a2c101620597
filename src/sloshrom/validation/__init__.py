"""Cross-validation of the library against independent software: AUTO-07p through bifpy
(:mod:`.auto07p`, optional: needs gfortran and ``pip install -e ".[validation]"``) and the comparison
table of the two (:mod:`.compare`).
"""
