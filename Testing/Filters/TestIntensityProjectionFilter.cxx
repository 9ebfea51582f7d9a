// Placeholder: the tests of this class are being written.
#include <gtest/gtest.h>
