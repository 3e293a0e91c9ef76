#!/usr/bin/perl -n
# The lines of report text (each "WHERE: TEXT") that hold a number typed
# by hand: a digit left once the values filled from the data ({{ }}), link
# targets, names in code, paths, references (Figure 2, Tables 2 and 4,
# eq. (9), (3)-(4)), the 1:2 of the resonance, the coefficient of a
# subscripted symbol (2 omega_1, in TeX 2\omega_1), subscripts (s_{10}) and identifiers (s10, NM4, omega_1) are
# taken out.  tests/test-report-text.sh runs it on the templates and on
# made-up lines that it must find.
    my ($where, $text) = /^(.*?: )(.*)$/;
    $text =~ s/\{\{.*?\}\}//g;                                  # filled from the data
    $text =~ s/\]\([^)]*\)/]/g; $text =~ s{https?://\S+}{}g;      # link targets
    $text =~ s/`[^`]*[A-Za-z][^`]*`//g;                          # names in code
    $text =~ s{\S*[A-Za-z]\S*/\S*}{}g;                            # paths
    $text =~ s/\b(Figures?|Figs?\.|Tables?|Sections?|Algorithm|eqs?\.)\s*\(?\d+(\.\d+)?\)?(\s*(-|,|and|or)\s*\(?\d+\)?)*//g;
    $text =~ s/\(\d+\)(-\(\d+\))?//g;                            # equation numbers
    $text =~ s/\b1:2\b//g;
    $text =~ s/\b\d (?=[A-Za-z]+[\d_])//g;                       # 2 omega_1, 2 p20
    $text =~ s/(?<![\d.])\d+(?=\\[A-Za-z]+_)//g;                 # in TeX: 2\omega_1
    $text =~ s/_\{?\d+\}?//g;                                     # in TeX: s_{10}, \omega_1
    $text =~ s/\b[A-Za-z_]+\d[A-Za-z0-9_]*//g;                   # identifiers
    print "$where$text\n" if $text =~ /\d/;
