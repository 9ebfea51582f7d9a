# Tests of Examples
