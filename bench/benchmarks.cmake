# One line per benchmark executable (kept separate so areas can add theirs).
