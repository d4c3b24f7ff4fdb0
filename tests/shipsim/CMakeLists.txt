# Tests of shipsim.
