#pragma once
// fastddsgen 2.3 writes the bound of a bounded string unqualified in its out-of-class member definitions
// (`fixed_string<MAX_ID>` outside namespace seatpan), which does not compile. Force-included into the
// generated sources: the IDL's constants made visible at global scope.
#include "seatpan.h"
using seatpan::MAX_ID;
using seatpan::MAX_MESSAGE;
using seatpan::MAX_NAME;
