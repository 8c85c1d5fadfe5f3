# Table of contents. Every notebook and page under book/ must be listed here (a test checks).
format: jb-book
root: book/intro
parts:
  - caption: The homework
    chapters:
      - file: book/statement
      - file: book/notation
      - file: book/glossary
      - file: book/references
  - caption: "Exercise 1: two masses on a rigid rod"
    chapters:
      - file: book/approach1
      - file: book/approach2
      - file: book/newton_euler
      - file: book/equivalence_ab
      - file: book/equivalence_ac
      - file: book/simulation
  - caption: "Exercise 2: the four-bar linkage"
    chapters:
      - file: book/fourbar_kinematics
      - file: book/fourbar_lagrange
      - file: book/fourbar_newton_euler
      - file: book/fourbar_forward_dynamics
      - file: book/fourbar_motion
  - caption: Assignments
    chapters:
      - file: book/assignments/homework
      - file: book/assignments/grading
