"""The warm command server: `fdc server start` keeps a process with fdc imported and its
serial kernels loaded; each command then runs in a fork of it (docs/getting-started.md).

key.py (where the server of this fdc and environment listens), client.py (a command sent to
it), daemon.py (the server: one fork per command). The client side imports the standard
library only: it runs before every command.
"""
