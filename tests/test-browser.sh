#!/bin/sh
# The report page in a real browser (Debian's chromium, headless): it
# loads, every image loads, and nothing is wider than the window, at 1280 px
# and at a phone's 390 px (headless Chromium opens no window narrower than
# 500 px: the lines say which width was measured).  A copy of the page in build/browser/ carries a
# probe that writes what it measured into the page once everything has
# loaded; screenshots stay there for a person to look at.
page=report/report.html
out=build/browser
[ -f "$page" ] || { echo "FAIL $page is missing (make report)"; exit 0; }
command -v chromium >/dev/null || { echo "FAIL chromium is not installed (make deps)"; exit 0; }
mkdir -p "$out"
probe='<script>window.addEventListener("load", function () {
  var im = document.images, broken = 0;
  for (var i = 0; i < im.length; i++)
    if (!im[i].complete || im[i].naturalWidth === 0) broken++;
  var p = document.createElement("pre");
  p.textContent = "probe images=" + im.length + " broken=" + broken +
    " width=" + document.documentElement.scrollWidth + " window=" + window.innerWidth;
  document.body.appendChild(p);
});</script>'
# the copy resolves the page's relative links from report/, as the page does
awk -v base="file://$PWD/report/" -v probe="$probe" '
    /<head>/ { sub(/<head>/, "<head><base href=\"" base "\">") }
    /<\/body>/ { sub(/<\/body>/, probe "</body>") } { print }' "$page" > "$out/probe.html"
browse() { # width height args...: headless chromium with a fresh profile
    w=$1 h=$2; shift 2
    profile=$(mktemp -d)
    timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic \
        --no-first-run --disable-background-networking --disable-component-update \
        --disable-sync --hide-scrollbars --user-data-dir="$profile" \
        --window-size="$w,$h" --virtual-time-budget=20000 "$@" 2>/dev/null
    rm -rf "$profile"
}
for w in 1280 390; do
    line=$(browse $w 900 --dump-dom "file://$PWD/$out/probe.html" | grep -o 'probe images=[0-9]* broken=[0-9]* width=[0-9]* window=[0-9]*')
    set -- $(echo "$line" | sed 's/[a-z]*=//g')
    # $2 images, $3 broken, $4 page width, $5 window width
    if [ -z "$line" ]; then
        echo "FAIL browser at $w px: the page did not load or the probe did not run"
        continue
    fi
    [ "$2" -ge 17 ] && [ "$3" -eq 0 ] && echo "PASS browser at $w px: all $2 images load" ||
        echo "FAIL browser at $w px: $3 of $2 images did not load"
    [ "$4" -le "$5" ] && echo "PASS browser at $w px: nothing overflows (page $4 px in a $5 px window)" ||
        echo "FAIL browser at $w px: the page is $4 px wide in a $5 px window"
    browse $w 2400 --screenshot="$PWD/$out/report-$w.png" "file://$PWD/$page" >/dev/null
    [ -s "$out/report-$w.png" ] && echo "PASS browser at $w px: screenshot $out/report-$w.png" ||
        echo "FAIL browser at $w px: no screenshot"
done
