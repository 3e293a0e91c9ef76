#!/bin/sh
# Table 1 as Markdown: the paper's model designations and the program and
# keys that compute each here.  Usage: sh report/table1.sh > report/table1.md
set -eu
echo "# Table 1. Model designations"
echo
echo "| Model | Description | Here |"
echo "|---|---|---|"
echo "| PM1 | Perturbation solution, first mode of a cantilever beam as basis function | \`perturb-elliptic\` (Algorithm 3.1) |"
echo "| NM1 | Numerical solution of the one-mode equations (9) | \`galerkin-integrate model=nm1\` |"
echo "| NM4 | Numerical solution of equations (3)-(4), four mode shapes of a cantilever beam as basis functions | \`galerkin-integrate model=nm modes=4\` |"
