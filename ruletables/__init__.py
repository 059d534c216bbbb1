"""The rule-table format: what the compiler writes and the engine reads (docs/tables.md).

Both sides import this package and it imports neither, so the compiler never reaches into
the engine and the engine never into the compiler. `FORMAT` changes whenever a table changes
shape; a table of another format is refused, never guessed at.
"""
FORMAT = 2
