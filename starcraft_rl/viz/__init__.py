"""The tools that draw: a unit's vision grids at one frame (inspect) and game replays (replay/)."""
