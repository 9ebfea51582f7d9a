// Placeholder: replaced by the phantom model.
#pragma once
