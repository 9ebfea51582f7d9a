// The main() of every GoogleTest executable: like gtest_main, but first makes vtkSMPTools
// multithreaded (the ParaView SDK's VTK defaults to its Sequential backend), so that tests
// comparing 1 and N threads compare different things.
#include "vtkConfocalThreads.h"

#include <gtest/gtest.h>

#include <iostream>

int main(int argc, char** argv)
{
  const char* backend = vtkConfocalThreads::UseParallelBackend();
  std::cout << "vtkSMPTools backend: " << backend << "\n";
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
