// The production loop (Server::run) with its reader thread, over a real pipe: exit codes, end of
// input, and diagnostics arriving after the real debounce.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>

#include "server/server.hpp"

namespace mgf::lsp {
namespace {

using namespace std::chrono_literals;

class PipeSession {
 public:
  PipeSession() {
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    read_fd_ = fds[0];
    write_fd_ = fds[1];
    server_ = std::make_unique<Server>(ServerOptions{[this](std::string_view b) {
                                                       const auto body =
                                                           b.substr(b.find("\r\n\r\n") + 4);
                                                       std::lock_guard lock(mutex_);
                                                       messages_.push_back(Json::parse(body));
                                                       arrived_.notify_all();
                                                     },
                                                     {},
                                                     kDefaultMaxMessageBytes,
                                                     {}});
    exit_code_ = std::async(std::launch::async, [this] {
      return server_->run([this](char* buffer, std::size_t size) -> std::size_t {
        const ssize_t n = ::read(read_fd_, buffer, size);
        return n > 0 ? static_cast<std::size_t>(n) : 0;
      });
    });
  }
  ~PipeSession() {
    close_input();
    if (exit_code_.valid()) exit_code_.wait();
    server_.reset();  // joins the reader, which has seen the end of input
    ::close(read_fd_);
  }

  void send(const Json& m) {
    const std::string f = frame_message(m.dump());
    ASSERT_EQ(::write(write_fd_, f.data(), f.size()), static_cast<ssize_t>(f.size()));
  }
  void close_input() {
    if (write_fd_ >= 0) ::close(write_fd_);
    write_fd_ = -1;
  }
  // Waits until a message satisfies `pred`; returns it, or null after `timeout`.
  Json wait_for(const std::function<bool(const Json&)>& pred,
                std::chrono::milliseconds timeout = 5s) {
    std::unique_lock lock(mutex_);
    Json found;
    arrived_.wait_for(lock, timeout, [&] {
      for (const Json& m : messages_)
        if (pred(m)) {
          found = m;
          return true;
        }
      return false;
    });
    return found;
  }
  int exit_code(std::chrono::seconds timeout = 5s) {
    if (exit_code_.wait_for(timeout) != std::future_status::ready) return -1;
    return exit_code_.get();
  }

 private:
  int read_fd_ = -1, write_fd_ = -1;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Json> messages_;
  std::unique_ptr<Server> server_;
  std::future<int> exit_code_;
};

Json request(int id, std::string_view method, Json params) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}};
}
Json notification(std::string_view method, Json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}
const Json kInit = request(1, "initialize", {{"capabilities", Json::object()}});
const std::string kUri = "file:///loop.mgf";
const std::string kClean = "v a =\n\tp 0 0 0\nsph a 1\n";  // no findings at all

TEST(ServerLoop, ShutdownExitIsZeroAndDiagnosticsFollowEdits) {
  PipeSession s;
  s.send(kInit);
  s.send(notification("initialized", Json::object()));
  s.send(
      notification("textDocument/didOpen",
                   {{"textDocument",
                     {{"uri", kUri}, {"languageId", "mgf"}, {"version", 1}, {"text", kClean}}}}));
  const auto diagnostics_for = [](int version) {
    return [version](const Json& m) {
      return m.value("method", "") == "textDocument/publishDiagnostics" &&
             m["params"]["version"] == version;
    };
  };
  const Json first = s.wait_for(diagnostics_for(1));
  ASSERT_FALSE(first.is_null()) << "diagnostics on open";
  EXPECT_TRUE(first["params"]["diagnostics"].empty());
  const auto t0 = std::chrono::steady_clock::now();
  s.send(notification("textDocument/didChange",
                      {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                       {"contentChanges", {{{"text", kClean + "Sph a 1\n"}}}}}));
  const Json second = s.wait_for(diagnostics_for(2));
  const auto waited = std::chrono::steady_clock::now() - t0;
  ASSERT_FALSE(second.is_null()) << "diagnostics after an edit, without any further message";
  EXPECT_EQ(second["params"]["diagnostics"][0]["code"], "MGF101");
  EXPECT_GE(waited, 25ms) << "the minimum debounce applies";
  s.send(request(2, "shutdown", nullptr));
  EXPECT_FALSE(s.wait_for([](const Json& m) { return m.value("id", Json()) == 2; }).is_null());
  s.send(notification("exit", nullptr));
  EXPECT_EQ(s.exit_code(), 0) << "exit ends the loop even though the pipe stays open";
}

TEST(ServerLoop, EndOfInputWithoutShutdownIsOne) {
  PipeSession s;
  s.send(kInit);
  EXPECT_FALSE(s.wait_for([](const Json& m) { return m.value("id", Json()) == 1; }).is_null());
  s.close_input();  // what Vim's ALE does
  EXPECT_EQ(s.exit_code(), 1);
}

TEST(ServerLoop, EndOfInputAfterShutdownIsZero) {
  PipeSession s;
  s.send(kInit);
  s.send(request(2, "shutdown", nullptr));
  EXPECT_FALSE(s.wait_for([](const Json& m) { return m.value("id", Json()) == 2; }).is_null());
  s.close_input();
  EXPECT_EQ(s.exit_code(), 0);
}

TEST(ServerLoop, ExitWithoutShutdownIsOne) {
  PipeSession s;
  s.send(kInit);
  s.send(notification("exit", nullptr));
  EXPECT_EQ(s.exit_code(), 1);
}

}  // namespace
}  // namespace mgf::lsp
