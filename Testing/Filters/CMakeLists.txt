# Tests of Filters
