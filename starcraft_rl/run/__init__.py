"""One run and its folder: the commands that play or train (duel, train, evaluate), checkpoints, the
run-folder layout and its files, and the worker pool they share."""
