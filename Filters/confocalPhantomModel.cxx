#include "confocalPhantomModel.h"
