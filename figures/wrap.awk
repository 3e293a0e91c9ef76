# Breaks a figure's title for a phone's copy of the figure
# (figures/style.gp's wrapped()): greedily into lines of at most `width`
# visible characters, only after ", ", "; " or ": " or before " (", each line
# wrapped in `open` and `shut` (a font group of gnuplot's enhanced text,
# such as "{/*0.85 " and "}", which a line break must not split).  Reads the title
# from standard input, on one line; writes it with real newlines.
function visible(s) { # enhanced text as shown: no markup, no braces
    gsub(/\{\/[^ ]* /, "", s); gsub(/[{}_^]/, "", s); return length(s)
}
{
    text = $0; n = 0
    # the pieces, each ending in the space of its break: ", ", "; " and ": "
    # stay with the piece before, " (" goes with the one after
    while (match(text, /(, |; |: | \()/)) {
        cut = RSTART + (substr(text, RSTART, 2) == " (" ? 0 : 1)
        piece[++n] = substr(text, 1, cut); text = substr(text, cut + 1)
    }
    piece[++n] = text
    line = ""; out = ""
    for (i = 1; i <= n; i++) {
        if (line != "" && visible(line piece[i]) > width + 1) {
            sub(/ $/, "", line); out = out open line shut "\n"; line = ""
        }
        line = line piece[i]
    }
    printf "%s%s%s%s", out, open, line, shut
}
