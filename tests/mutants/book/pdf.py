"""Planted mistakes for lib/book/pdf.py (see tests/mutation_check.py)."""

MODULE = "lib/book/pdf.py"
TESTS = ["tests/book/test_pdf.py"]
MUTANTS = [
    ("a tool on PATH reported missing",
     "    return [tool for tool in TOOLS if which(tool) is None]",
     "    return [tool for tool in TOOLS if which(tool) is not None]"),
    ("the message names xelatex's package alone",
     """f"{' '.join(DEBIAN_PACKAGES)}")""",
     """"texlive-xetex")"""),
    ("the hand-out is the preface",
     '''f"format: jb-book\\nroot: {page}\\n")''',
     '''"format: jb-book\\nroot: book/intro\\n")'''),
    ("the hand-out prints the code",
     '''    sphinx["nb_remove_code_source"] = True''',
     '''    sphinx["nb_remove_code_source"] = False'''),
    ("the LaTeX build's warnings no longer errors",
     '''"-W", "-n", "--keep-going"]''',
     '''"-n", "--keep-going"]'''),
]
