# Tests of app/ (filled in with the code they test).
