#!/bin/sh
# The report page in a real browser (Debian's chromium, headless): it
# loads, every image loads, nothing is wider than the viewport, and no
# table cell breaks a number across lines, at 1280 px and at a phone's
# 390 px.  And no link of the report or of its atlas page points to a
# missing file or anchor.  The page is opened in a frame of that
# width inside a probe page (headless Chromium opens no window narrower
# than 500 px), which writes what it measured once the frame has loaded.
# Screenshots stay in build/browser/ for a person to look at.
page="$PWD/report/report.html"
out=build/browser
[ -f "$page" ] || { echo "FAIL report/report.html is missing (make report)"; exit 0; }
command -v chromium >/dev/null || { echo "FAIL chromium is not installed (make deps)"; exit 0; }
mkdir -p "$out"
# No control character in the pages' Markdown (a TAB from an echo that
# read "\t" in $\tau_b$, which pandoc keeps in the maths).
controls=$(grep -lP '[\x00-\x09\x0b-\x1f\x7f]' report/*.md report/cases/*.md 2>/dev/null)
[ -z "$controls" ] && echo "PASS report pages: no control characters in their Markdown" ||
    echo "FAIL report pages: control characters in $controls"
# The text height of the figures' PNGs, wide and narrow, in pixels (figures/style.gp).
text_px=$(sed -n 's/.*pngcairo.*font "DejaVu Sans,\([0-9.]*\)".*/\1/p' figures/style.gp)
frame() { # width height [page]: a probe page framing the report
    cat <<EOT
<!DOCTYPE html><html><body style="margin:0">
<iframe id="page" src="file://${3:-$page}" style="width:$1px;height:$2px;border:0"></iframe>
<script>var TEXT_PX = $text_px;
document.getElementById("page").addEventListener("load", function () {
  var d = this.contentDocument, p = document.createElement("pre");
  if (!d) { p.textContent = "probe: no access to the page"; } else {
    var im = d.images, broken = 0;
    for (var i = 0; i < im.length; i++)
      if (!im[i].complete || im[i].naturalWidth === 0) broken++;
    // A number in a table cell is broken when its text lies on more
    // than one line box.
    var cells = d.querySelectorAll("td, th"), numbers = 0, split = 0, example = "-";
    for (var c = 0; c < cells.length; c++) {
      var walk = d.createTreeWalker(cells[c], NodeFilter.SHOW_TEXT), node;
      while ((node = walk.nextNode())) {
        var re = /[-+]?[0-9][0-9.eE+-]*/g, m;
        while ((m = re.exec(node.data))) {
          var r = d.createRange(), tops = {}, rects;
          r.setStart(node, m.index); r.setEnd(node, m.index + m[0].length);
          rects = r.getClientRects(); numbers++;
          for (var k = 0; k < rects.length; k++) tops[Math.round(rects[k].top)] = 1;
          if (Object.keys(tops).length > 1) { split++; if (example === "-") example = m[0]; }
        }
      }
    }
    // The figures' text at its displayed size: the PNG's text height
    // (TEXT_PX, figures/style.gp's) scaled as the page scales the figure
    // (the copy the page chose for this width); and the figures that a
    // reader would have to scroll sideways to see whole.
    var figs = d.querySelectorAll(".figure img"), small = 1e9, wide = 0;
    for (var f = 0; f < figs.length; f++) {
      var box = figs[f].getBoundingClientRect();
      if (figs[f].naturalWidth) small = Math.min(small, TEXT_PX * box.width / figs[f].naturalWidth);
      if (box.left < 0 || box.right > this.contentWindow.innerWidth) wide++;
    }
    // The right edge of a table's column n, the furthest of its cells.
    function right(id, n) {
      var cells = d.querySelectorAll("#" + id + " tr > :nth-child(" + n + ")"), r = 0;
      for (var k = 0; k < cells.length; k++) r = Math.max(r, cells[k].getBoundingClientRect().right);
      return Math.round(r);
    }
    // The tables whose outcome column (the second) is still in view once
    // the table is scrolled sideways to its end.
    function kept(id) {
      var t = d.querySelector("#" + id + " table"), c = d.querySelector("#" + id + " tr > :nth-child(2)");
      if (!t || !c) return 0;
      t.scrollLeft = t.scrollWidth;
      var tb = t.getBoundingClientRect(), cb = c.getBoundingClientRect(), seen = cb.left >= tb.left - 1 && cb.right <= tb.right + 1;
      t.scrollLeft = 0;
      return seen ? 1 : 0;
    }
    var kept_columns = kept("verdict-table") + kept("readings-table");
    // A paragraph of some length that the page says twice.
    var ps = d.querySelectorAll("p"), seen = {}, repeated = 0, again = "-";
    for (var q = 0; q < ps.length; q++) {
      var t = ps[q].textContent.replace(/\s+/g, " ").trim();
      if (t.length < 60) continue;
      if (seen[t]) { repeated++; if (again === "-") again = t.slice(0, 40).replace(/ /g, "_"); }
      seen[t] = 1;
    }
    var maths = d.querySelectorAll("math"), unrendered = 0;
    for (var mm = 0; mm < maths.length; mm++) {
      var b = maths[mm].getBoundingClientRect();
      if (b.width === 0 || b.height === 0) unrendered++;
    }
    p.textContent = "probe figtext=" + small.toFixed(1) + " figures=" + figs.length + " wide=" + wide + " kept=" + kept_columns + " status=" + right("verdict-table", 2) +
      " readings=" + right("readings-table", 4) + " repeated=" + repeated + " again=" + again +
      " math=" + maths.length + " unrendered=" + unrendered + " images=" + im.length + " broken=" + broken +
      " width=" + d.documentElement.scrollWidth + " viewport=" + this.contentWindow.innerWidth +
      " numbers=" + numbers + " split=" + split + " example=" + example;
  }
  document.body.appendChild(p);
});</script></body></html>
EOT
}
browse() { # window-width window-height args...: headless, a fresh profile
    ww=$1 wh=$2; shift 2
    profile=$(mktemp -d)
    timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic \
        --no-first-run --disable-background-networking --disable-component-update \
        --disable-sync --hide-scrollbars --allow-file-access-from-files \
        --user-data-dir="$profile" --window-size="$ww,$wh" --virtual-time-budget=20000 \
        "$@" 2>/dev/null
    rm -rf "$profile"
}
for w in 1280 390; do
    frame $w 900 > "$out/probe-$w.html"
    line=$(browse 1400 1000 --dump-dom "file://$PWD/$out/probe-$w.html" |
           grep -o 'probe figtext=[0-9.]* figures=[0-9]* wide=[0-9]* kept=[0-9]* status=[0-9]* readings=[0-9]* repeated=[0-9]* again=[^ ]* math=[0-9]* unrendered=[0-9]* images=[0-9]* broken=[0-9]* width=[0-9]* viewport=[0-9]* numbers=[0-9]* split=[0-9]* example=[^ <]*')
    if [ -z "$line" ]; then
        echo "FAIL browser at $w px: the page did not load or the probe did not run"
        continue
    fi
    set -- $(echo "$line" | sed 's/[a-z_]*=//g') # probe figtext figures wide kept status readings repeated again math unrendered, then:
    figtext=$2 figures=$3 wide=$4 kept=$5 status=$6 readings=$7 repeated=$8 again=$9 math=${10} unrendered=${11}
    shift 11
    set -- probe "$@" # images broken width viewport numbers split example
    [ "$5" -eq "$w" ] && [ "$2" -ge 17 ] && [ "$3" -eq 0 ] &&
        echo "PASS browser at $w px: all $2 images load" ||
        echo "FAIL browser at $w px: $3 of $2 images did not load (viewport $5 px)"
    [ "$4" -le "$5" ] && echo "PASS browser at $w px: nothing overflows (page $4 px wide)" ||
        echo "FAIL browser at $w px: the page is $4 px wide in a $5 px viewport"
    [ "$6" -gt 100 ] && [ "$7" -eq 0 ] && echo "PASS browser at $w px: none of the $6 numbers in table cells is broken across lines" ||
        echo "FAIL browser at $w px: $7 of $6 numbers in table cells break across lines (e.g. $8)"
    # The rules for a reader at this width: figure text of 9 px or more,
    # the verdict table's status and the readings' fits in view, no
    # paragraph said twice, every formula rendered.
    awk -v t="$figtext" 'BEGIN { exit !(t >= 9) }' &&
        echo "PASS browser at $w px: the figures' text is $figtext px or taller" ||
        echo "FAIL browser at $w px: the figures' text is $figtext px, under 9"
    [ "$figures" -ge 18 ] && [ "$wide" -eq 0 ] && echo "PASS browser at $w px: all $figures figures lie whole in the view" ||
        echo "FAIL browser at $w px: $wide of $figures figures reach past the view"
    [ "$status" -gt 0 ] && [ "$status" -le "$w" ] && [ "$readings" -gt 0 ] && [ "$readings" -le "$w" ] &&
        echo "PASS browser at $w px: the verdict table's status (to $status px) and the readings' fits (to $readings px) are in view" ||
        echo "FAIL browser at $w px: the verdict table's status ends at $status px, the readings' fits at $readings px, in a $w px view"
    [ "$kept" -eq 2 ] && echo "PASS browser at $w px: the verdict table's status and the readings' reading stay in view when the tables scroll sideways" ||
        echo "FAIL browser at $w px: $((2 - kept)) of the two tables lose their outcome column when scrolled sideways"
    [ "$repeated" -eq 0 ] && echo "PASS browser at $w px: no paragraph is said twice" ||
        echo "FAIL browser at $w px: $repeated paragraphs are said twice (e.g. $again)"
    [ "$math" -gt 0 ] && [ "$unrendered" -eq 0 ] && echo "PASS browser at $w px: all $math formulas are rendered (MathML)" ||
        echo "FAIL browser at $w px: $unrendered of $math formulas are not rendered"
    frame $w 2400 > "$out/shot-$w.html"
    browse $(( w > 500 ? w : 500 )) 2400 --screenshot="$PWD/$out/report-$w.png" "file://$PWD/$out/shot-$w.html" >/dev/null
    [ -s "$out/report-$w.png" ] && echo "PASS browser at $w px: screenshot $out/report-$w.png" ||
        echo "FAIL browser at $w px: no screenshot"
done

# The atlas page's figures by the same rules, at a phone's width.
atlas=$(ls report/atlas.html report/atlas-quick.html 2>/dev/null | head -n 1)
if [ -n "$atlas" ]; then
    frame 390 900 "$PWD/$atlas" > "$out/probe-atlas-390.html"
    set -- $(browse 1400 1000 --dump-dom "file://$PWD/$out/probe-atlas-390.html" |
             grep -o 'probe figtext=[0-9.]* figures=[0-9]* wide=[0-9]*' | sed 's/[a-z]*=//g')
    [ $# -eq 4 ] && [ "$3" -ge 1 ] && [ "$4" -eq 0 ] && awk -v t="$2" 'BEGIN { exit !(t >= 9) }' &&
        echo "PASS browser at 390 px: $atlas's $3 figures lie whole in the view, their text $2 px or taller" ||
        echo "FAIL browser at 390 px: $atlas's figures: text ${2:-?} px, ${4:-?} of ${3:-?} reach past the view"
fi

# Every link and image of the pages names a file that exists, and every
# #anchor an id of its page.
for html in report/report.html report/atlas.html report/atlas-quick.html; do
    [ -f "$html" ] || continue
    bad=$(grep -o '\(href\|src\|srcset\)="[^"]*"' "$html" | sed 's/^[a-z]*="//; s/"$//' | sort -u | while read -r link; do
        case $link in
        http://*|https://*|mailto:*) ;;
        \#*) grep -q "id=\"${link#\#}\"" "$html" || echo "$link" ;;
        *) [ -e "report/${link%%#*}" ] || echo "$link" ;;
        esac
    done | paste -sd ' ')
    n=$(grep -o '\(href\|src\)="[^"]*"' "$html" | sort -u | wc -l)
    [ -z "$bad" ] && echo "PASS links of $html: all $n lead to a file or anchor that exists" ||
        echo "FAIL links of $html: missing: $bad"
    # an anchor names one element: an id given twice leads to the first only
    twice=$(grep -o ' id="[^"]*"' "$html" | sort | uniq -d | sed 's/ id="//; s/"$//' | paste -sd ' ')
    [ -z "$twice" ] && echo "PASS ids of $html: each names one element" ||
        echo "FAIL ids of $html: given more than once: $twice"
done
