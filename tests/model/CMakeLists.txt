# Tests of model/ (filled in with the code they test).
