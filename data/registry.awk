# What make knows of the cases as it reads the Makefile, in one process:
# the registry (params/cases/NAME.par, one file a case, NAME its name),
# the user's case of `make case CASE=FILE` (user=FILE, last), the figures'
# inputs (report/figures.tsv) and the published values' files
# (tests/published.tsv).  One line of words for make's text functions:
#   case:NAME            each case, the registry's in name order, then the user's
#   NAME:file=PATH       its parameter file
#   NAME:KEY=V,V...      the keys make reads (blanks become commas)
#   NAME:published=yes   tests/published.tsv compares its matched sigma
#   figure:FIG=NAME      the case a figure of the paper draws
#   inputs:FIG=F,F...    a figure's inputs, CASE standing for its case's name
#   published-file:PATH  a file that tests/published.tsv compares
# A case file is read as params.c reads it (key = value, # comments); every
# value is checked by bin/case-check, the first step of a case.  What only
# make can see is checked here, and printed as FILE:LINE: why, with the word
# `error` for make to stop on: a name that is not a plain word, a user's
# case named like one of the registry, a figure or table claimed by a
# user's case (its outputs are its own) or by two cases.
#   awk -v user=FILE -f data/registry.awk report/figures.tsv tests/published.tsv params/cases/*.par FILE
BEGIN { FS = "\t"; keys = "model modes figures table eq41_phases reading_periods continuum_modes continuum_static" }
function fail(where, why) { printf "%s: %s\n", where, why > "/dev/stderr"; failed = 1 }
function add(word) { out = out (out == "" ? "" : " ") word }
FILENAME == "report/figures.tsv" {
    if (FNR > 1) { gsub(/ /, ",", $2); add("inputs:" $1 "=" $2) }
    next
}
FILENAME == "tests/published.tsv" {
    if (FNR == 1) next
    if (!($8 in listed)) { listed[$8] = 1; add("published-file:" $8) }
    if ($9 == "#sigma") published[$8] = 1
    next
}
FNR == 1 {
    name = FILENAME; sub(/^.*\//, "", name); sub(/\.par$/, "", name)
    is_user = (user != "" && FILENAME == user)
    if (name !~ /^[A-Za-z0-9][A-Za-z0-9_]*(-[A-Za-z0-9_]+)*$/ || name ~ /-reading-/ || FILENAME !~ /\.par$/)
        fail(FILENAME, "a case's file is NAME.par, NAME letters, digits and '_' in words joined by single '-' (not '-reading-')")
    else if (is_user && (name in seen))
        fail(FILENAME, "named like the case " name " of the registry (" seen[name] "): its outputs would be that case's; rename it")
    seen[name] = FILENAME
    add("case:" name); add(name ":file=" FILENAME)
    if (("data/" name "-match.dat") in published) add(name ":published=yes")
}
{
    text = $0; sub(/#.*/, "", text)
    if (text !~ /=/) next
    key = text; sub(/=.*/, "", key); gsub(/[ \t]/, "", key)
    value = text; sub(/^[^=]*=[ \t]*/, "", value); sub(/[ \t]+$/, "", value)
    if (index(" " keys " ", " " key " ") == 0) next
    if (is_user && (key == "figures" || key == "table"))
        fail(FILENAME ":" FNR, "key '" key "': only a case of the registry feeds the paper's figures and tables")
    if (key == "figures") {
        n = split(value, fig, /[ \t,]+/)
        for (i = 1; i <= n; i++) {
            if (fig[i] in drawn) fail(FILENAME ":" FNR, "key 'figures': " fig[i] " is drawn from the case " drawn[fig[i]] " already")
            drawn[fig[i]] = name
            add("figure:" fig[i] "=" name)
        }
    }
    gsub(/[ \t,]+/, ",", value)
    add(name ":" key "=" value)
}
END { if (failed) add("error"); print out }
