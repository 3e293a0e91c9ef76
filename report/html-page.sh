#!/bin/sh
# The HTML page OUTPUT of the Markdown INPUT with pandoc, where pandoc is
# installed (make deps installs it): one title (the Markdown's own; TITLE
# only names the page, and it comes first, before the contents), a contents list, images without pandoc's repeated
# "Figure N" captions, numbers in tables kept whole (report/numbers.lua),
# maths as MathML (no script), the abstract first and the contents folded
# (report/page.html: pandoc's own template, with the contents in a
# <details>), and report/report.css.
# Usage: sh report/html-page.sh TITLE INPUT OUTPUT [CSS]   (CSS: the style
# sheet's address from the page, report.css unless given)
# Through a temporary of this process's own, as report/markdown.sh.
set -eu
command -v pandoc >/dev/null || { printf 'pandoc not installed: no HTML page %s\n' "$3"; exit 0; }
. solvers/temporary.sh
temporary "$3"
pandoc -s -t html --template=report/page.html --mathml --toc --toc-depth=2 --shift-heading-level-by=-1 -f markdown-implicit_figures \
    --lua-filter=report/numbers.lua \
    --metadata pagetitle="$1" --css "${4:-report.css}" -o "$tmp" "$2" && mv "$tmp" "$3"
