# Tests of scenes.
