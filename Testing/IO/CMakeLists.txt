# Tests of IO
