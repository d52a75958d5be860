// The session of a build without MPI (parallel_session_serial.cpp), compiled into this test
// whatever the build found, so that an MPI build tests it too: started by a launcher that made
// several ranks it refuses, naming the count and what to do, rather than let every rank run
// every sample into the same files; started alone, or as one rank, it is one process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "ensemble/parallel_session.hpp"

using namespace saltation::ensemble;

namespace {
void clear_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"}) unsetenv(v);
}
char arg0[] = "saltation";
char* args[] = {arg0, nullptr};
}  // namespace

TEST(SerialSession, RefusesSeveralRanks) {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    clear_launcher();
    setenv(variable, "3", 1);
    int argc = 1;
    char** argv = args;
    try {
      ParallelSession session(argc, argv);
      ADD_FAILURE() << variable << "=3: a build without MPI started as 3 ranks";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("started as one of 3 ranks"), std::string::npos) << what;
      EXPECT_NE(what.find("built without MPI"), std::string::npos) << what;
      EXPECT_NE(what.find("libopenmpi-dev"), std::string::npos) << what;
    }
  }
  clear_launcher();
}

TEST(SerialSession, OneRankIsOneProcess) {
  for (const char* size : {"", "1"}) {
    clear_launcher();
    if (*size) setenv("OMPI_COMM_WORLD_SIZE", size, 1);
    int argc = 1;
    char** argv = args;
    ParallelSession session(argc, argv);
    EXPECT_FALSE(ParallelSession::built_with_mpi());
    EXPECT_EQ(session.world().size(), 1) << size;
    EXPECT_EQ(session.world().rank(), 0) << size;
  }
  clear_launcher();
}
