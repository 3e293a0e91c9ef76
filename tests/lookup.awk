# Value of one quantity in a data file of this project.
#   awk -v column=NAME -v row=N -f tests/lookup.awk FILE
# column "#NAME" reads the header line "# result NAME = value"; otherwise
# NAME is a column of the column line and N the 1-based data row.
BEGIN { found = 0 }
/^#/ {
    if (substr(column, 1, 1) == "#" && $2 == "result" && \
        $3 == substr(column, 2) && $4 == "=") { print $5; found = 1; exit }
    next
}
!header { for (i = 1; i <= NF; i++) index_of[$i] = i; header = 1; next }
{
    if (++n == row && (column in index_of)) {
        print $(index_of[column]); found = 1; exit
    }
}
END { if (!found) exit 1 }
