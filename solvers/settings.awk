# The settings given to make on its command line, each against its type
# (TYPE.NAME in the Makefile, beside its default), as make reads: one line
# on standard error for each refused, and the word `error` on standard
# output for make to stop on.
#   awk -f solvers/settings.awk NAME=TYPE=VALUE...
# Types:
#   count        a whole number above zero
#   number       a decimal number above zero
#   doubling     counts, each twice the one before, at least four (the
#                continuum study extrapolates over the last three and checks
#                the triple before: bin/continuum-limit)
#   words        names (lower-case letters, digits, '_'), at least one, none twice
#   readings     MODEL or MODEL-N words (data/readings.mk), none twice
#   assignments  KEY=VALUE words, each KEY a name given once, each VALUE a
#                name or a number
function number(x) { return x ~ /^[+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/ && x + 0 > 0 }
function count(x) { return x ~ /^[1-9][0-9]*$/ }
function why(type, value,    n, w, i, seen, kv) {
    n = split(value, w, " ")
    if (type == "count") return n == 1 && count(w[1]) ? "" : "not a whole number above zero"
    if (type == "number") return n == 1 && number(w[1]) ? "" : "not a decimal number above zero"
    if (n == 0) return "empty"
    for (i = 1; i <= n; i++) {
        if (type == "doubling") {
            if (!count(w[i])) return "'" w[i] "' is not a whole number above zero"
            if (i > 1 && w[i] != 2 * w[i - 1]) return w[i] " after " w[i - 1] ": each count must be twice the one before"
        } else if (type == "words" || type == "readings") {
            if (type == "words" && w[i] !~ /^[a-z][a-z0-9_]*$/) return "'" w[i] "' is not a name"
            if (type == "readings" && w[i] !~ /^[a-z][a-z0-9]*(-[1-9][0-9]*)?$/) return "'" w[i] "' is not MODEL or MODEL-N"
            if (w[i] in seen) return "'" w[i] "' is given twice"
            seen[w[i]] = 1
        } else if (type == "assignments") {
            if (split(w[i], kv, "=") != 2 || kv[1] !~ /^[a-z][a-z0-9_]*$/ || !(kv[2] ~ /^[a-z][a-z0-9_]*$/ || number(kv[2])))
                return "'" w[i] "' is not KEY=VALUE (a name, and a name or a number above zero)"
            if (kv[1] in seen) return "key '" kv[1] "' is given twice"
            seen[kv[1]] = 1
        } else return "unknown type '" type "'"
    }
    if (type == "doubling" && n < 4) return "fewer than four counts"
    return ""
}
BEGIN {
    for (i = 1; i < ARGC; i++) {
        name = ARGV[i]; sub(/=.*/, "", name)
        rest = substr(ARGV[i], length(name) + 2); type = rest; sub(/=.*/, "", type)
        value = substr(rest, length(type) + 2)
        if ((w = why(type, value)) != "") {
            printf "make: %s = '%s': %s (a setting of type %s)\n", name, value, w, type > "/dev/stderr"
            bad = 1
        }
    }
    if (bad) print "error"
    exit
}
