# Tests of monitor/ (filled in with the code they test).
