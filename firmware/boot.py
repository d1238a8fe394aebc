# boot.py: runs before main.py. Kept trivial so a bad edit cannot lock the board out:
# everything that can fail lives in main.py, behind the REPL escapes documented there.
