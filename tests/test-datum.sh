#!/bin/sh
# datum, the one reader of the project's files: each kind of key and row
# on a small file whose answers are known, every value exactly as the file
# writes it (a reader that reformats would change the report's digits);
# templates: lookups, formats, intervals and parameters, and nothing else
# (arithmetic, a choice, a function, a bare number: each refused, so that
# a template cannot decide what the report states); and a missing file,
# key or row exits 2 naming the template's file and line.
SUITE=datum
. tests/lib.sh
is() { [ "$2" = "$3" ] && pass "$1" || fail "$1: got '$2', expected '$3'"; }
cat > "$dir/d.dat" <<'EOT'
# prog sources:0123456789ab
# parameter file: case.par (fnv1a64 0011)
# m = 1.0  (case.par:3)
# columns = s tip  (command line, argument 2)
# result sigma = -0.0097504673806212885
n fem exact
1 2.8912383956854506 2.8912383956908632
2 14.22542831676955 14.225428316769277
# result tau = 1e-4
EOT
printf 'id\tvalue\tfile\tnote\nk1\t1.8751\ta.dat\t\nk2\t4.6941\tb.dat\tsecond\n' > "$dir/t.tsv"
d() { "$BIN/datum" "$@" 2>"$dir/err"; }
is "a result line, its text unchanged" "$(d "$dir/d.dat" '#sigma')" -0.0097504673806212885
is "a result line after the rows" "$(d "$dir/d.dat" '#tau')" 1e-4
is "a parameter line, without where it was set" "$(d "$dir/d.dat" @m)" 1.0
is "a note line" "$(d "$dir/d.dat" '@parameter file')" case.par
is "a parameter line holding blanks" "$(d "$dir/d.dat" @columns)" "s tip"
is "a cell by row number" "$(d "$dir/d.dat" exact 2)" 14.225428316769277
is "a cell of the last row" "$(d "$dir/d.dat" fem last)" 14.22542831676955
is "a cell by another column's value" "$(d "$dir/d.dat" fem n=2)" 14.22542831676955
is "a table's cell by two columns' values" "$(d "$dir/t.tsv" value 'id=k2&file=b.dat')" 4.6941
is "a table's empty last field" "$(d "$dir/t.tsv" note id=k1)" ""
is "ROW - on a result" "$(d "$dir/d.dat" '#sigma' -)" -0.0097504673806212885
for bad in "$dir/none.dat:#sigma:cannot open" "$dir/d.dat:#nope:has no result 'nope'" \
           "$dir/d.dat:fem:needs a row" "$dir/d.dat:fem 3:not a number from 1 to 2" \
           "$dir/d.dat:nope 1:has no column 'nope'" "$dir/t.tsv:value id=k9:has no row with id=k9" \
           "$dir/d.dat:#sigma 1:takes no row"; do
    file=${bad%%:*}; rest=${bad#*:}; args=${rest%%:*}; want=${rest#*:}
    d "$file" $args >/dev/null; rc=$?
    [ $rc -eq 2 ] && grep -q "$want" "$dir/err" && pass "refuses '$args': $want" ||
        fail "'$args' gave status $rc: $(cat "$dir/err")"
done
cat > "$dir/in.md" <<EOT
a {{ $dir/d.dat:#sigma | %.6f }} b {{$dir/d.dat:fem:1}} c {{ $dir/d.dat:#tau | %+.1e }}
h {{ interval($dir/d.dat:fem:1, $dir/d.dat:exact:1) }} p {{ $dir/{file}:exact:last | %.3f }}
EOT
printf 'a -0.009750 b 2.8912383956854506 c +1.0e-04\nh [2.8912383956855, 2.8912383956909] p 14.225\n' > "$dir/want"
if d -t "$dir/in.md" file=d.dat > "$dir/out"; then
    cmp -s "$dir/out" "$dir/want" && pass "a template filled: lookups, formats, an interval, a parameter" ||
        fail "template: got $(cat "$dir/out"), expected $(cat "$dir/want")"
else
    fail "template: $(cat "$dir/err")"
fi
for bad in "x {{ $dir/d.dat:#nope }};in.md:1: .*has no result" "ok\nx {{ $dir/d.dat:#tau + 1 }};in.md:2: unexpected '+ 1" \
           "x {{ $dir/d.dat:#tau;in.md:1: a '{{' without" "{{ $dir/d.dat:#tau | %d }};in.md:1: .*is not a format" \
           "{{ $dir/d.dat:#tau > 0 ? a : b }};in.md:1: unexpected '> 0" "{{ abs($dir/d.dat:#tau) }};in.md:1: 'abs' is not a lookup" \
           "{{ 1 }};in.md:1: '1' is not a lookup" "{{ (1) }};in.md:1: '(' is not a lookup" \
           "{{ colmax($dir/d.dat:fem) }};in.md:1: 'colmax' is not a lookup" "{{ }};in.md:1: 'the end' is not a lookup"; do
    printf "${bad%%;*}\n" > "$dir/in.md"; want=${bad#*;}
    d -t "$dir/in.md" >/dev/null; rc=$?
    [ $rc -eq 2 ] && grep -q "$want" "$dir/err" && pass "a template refused: $want" ||
        fail "template '${bad%%;*}' gave status $rc: $(cat "$dir/err")"
done

# A reader that never prints a wrong number: every instance of the class
# (issue 32, item 5), a template line or a data file that must fail with
# status 2, the file, the line and why, and print nothing.
printf '# t sources:0\n# result x = inf\n# result y = nan\na b\n1 2\n' > "$dir/inf.dat"
printf '# t sources:0\n# result x = 1\n# result x = 2\na b\n1 2\n' > "$dir/twice.dat"
# header lines shorter than the name looked up: a lookup reads no further
# than each line (the sanitizer build checks it)
printf '# t\n# x: 1\n# y = 2\na\n1\n' > "$dir/shortheader.dat"
printf '# t sources:0\na b\n1 2\n3\n' > "$dir/short.dat"
while IFS='|' read -r what line want; do
    printf '%s\n' "$line" | sed 's/¦/|/g' > "$dir/in.md"
    d -t "$dir/in.md" > "$dir/out"; rc=$?
    [ $rc -eq 2 ] && [ ! -s "$dir/out" ] && grep -q "in.md:1: .*$want" "$dir/err" && pass "a template refused, $what: $want" ||
        fail "template $what gave status $rc, printed '$(cat "$dir/out")': $(cat "$dir/err")"
done <<EOT
%ng|{{ $dir/d.dat:#tau ¦ %ng }}|is not a format
%sg|{{ $dir/d.dat:#tau ¦ %sg }}|is not a format
%dg|{{ $dir/d.dat:#tau ¦ %dg }}|is not a format
%Lg|{{ $dir/d.dat:#tau ¦ %Lg }}|is not a format
%*g|{{ $dir/d.dat:#tau ¦ %*g }}|is not a format
a width of three digits|{{ $dir/d.dat:#tau ¦ %100g }}|is not a format
an infinite value in a file|{{ $dir/inf.dat:#x }}|not a finite number
a nan in a file|{{ $dir/inf.dat:#y }}|not a finite number
a result given twice|{{ $dir/twice.dat:#x }}|given twice
a name longer than every header line|{{ $dir/shortheader.dat:@a_name_longer_than_any_line }}|has no parameter line
a result name longer than every header line|{{ $dir/shortheader.dat:#a_name_longer_than_any_line }}|has no result
a row shorter than its header|{{ $dir/short.dat:b:2 }}|1 cells where the columns are 2
EOT
# Inputs that are not data files, and a byte-order mark, which is not part
# of the first line's text.
for x in "$dir:a directory" "/dev/zero:a device"; do
    d "${x%%:*}" '#x' > "$dir/out"; rc=$?
    [ $rc -eq 2 ] && [ ! -s "$dir/out" ] && grep -q "${x#*:}" "$dir/err" && pass "refuses ${x#*:}: $(cat "$dir/err")" ||
        fail "${x#*:} gave status $rc: $(cat "$dir/err")"
done
printf '\357\273\277# t sources:0\n# result x = 7\na b\n1 2\n' > "$dir/bom.dat"
is "a byte-order mark before the first # line" "$(d "$dir/bom.dat" '#x')" 7
printf '\357\273\277a\tb\n1\t2\n' > "$dir/bom.tsv"
is "a byte-order mark before a table's column names" "$(d "$dir/bom.tsv" a 1)" 1
printf '# t sources:0\na b\n1 2\n\n3 4\n' > "$dir/blocks.dat"
is "a blank line between a sweep's blocks is no row" "$(d "$dir/blocks.dat" a 2)" 3
