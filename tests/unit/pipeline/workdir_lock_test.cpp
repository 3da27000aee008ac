// The workdir lock: a live owner refuses a second run; a dead owner's lock is taken over.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "exec/workdir.hpp"

namespace gsx::exec {
namespace {

namespace fs = std::filesystem;

Workdir temporary_workdir(const std::string& name) {
  Workdir w{fs::temp_directory_path() / ("gsx_lock_test_" + name + std::to_string(::getpid()))};
  fs::remove_all(w.root);
  fs::create_directories(w.root);
  return w;
}

TEST(WorkdirLock, SecondOwnerIsRefusedWithThePid) {
  const Workdir w = temporary_workdir("second");
  {
    WorkdirLock first(w);
    // A child process stands for the second `gsx run`.
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        WorkdirLock second(w);
        ::_exit(1);
      } catch (const WorkdirLocked& e) {
        const std::string message = e.what();
        ::_exit(message.find(std::to_string(::getppid())) != std::string::npos ? 0 : 2);
      }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  EXPECT_FALSE(fs::exists(w.lock_file()));
  WorkdirLock again(w);  // released on destruction
  fs::remove_all(w.root);
}

TEST(WorkdirLock, StaleLockOfADeadProcessIsTakenOver) {
  const Workdir w = temporary_workdir("stale");
  const pid_t child = ::fork();
  if (child == 0) {
    WorkdirLock dying(w);
    ::_exit(0);  // dies holding the lock, without running destructors
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(fs::exists(w.lock_file()));
  WorkdirLock taken(w);
  ASSERT_TRUE(taken.taken_over_from().has_value());
  EXPECT_NE(taken.taken_over_from()->find(std::to_string(child)), std::string::npos);
  fs::remove_all(w.root);
}

}  // namespace
}  // namespace gsx::exec
