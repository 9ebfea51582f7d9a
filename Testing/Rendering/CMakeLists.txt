# Tests of Rendering
