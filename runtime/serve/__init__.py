"""`innerspeech serve`: ACT-R 7's dispatcher protocol over this engine.

protocol — the wire: JSON messages ended by ASCII 4, results and errors by id.
dispatcher — the table of commands (the server's own and the clients'), monitors, connections.
values — ACT-R's wire encoding of names, strings and lists.
commands — the ACT-R commands a client calls, over one model at a time.
server — the TCP server and the command line.
"""
