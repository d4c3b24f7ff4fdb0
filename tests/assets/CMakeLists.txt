# Tests of assets.
