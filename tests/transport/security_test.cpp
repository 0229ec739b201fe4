// DDS Security (docs/security.md) between processes, at the transport level: a peer process per
// identity (superion-security-peer), the security folder made by scripts/make-security.sh.
// Domains 110..119. Skipped with a message when the security plugins or openssl are missing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include "child_process.h"
#include "superion/transport/dds_config.h"

namespace superion::transport {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ::testing::HasSubstr;
using superion::testing::ChildProcess;

constexpr const char* kOff = "";  // no identity: security off

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!security_plugin_dir()) {
      skip_reason_ = new std::string("the DDS Security plugins (libdds_security_*.so) are not installed");
      return;
    }
    if (std::system("command -v openssl >/dev/null 2>&1") != 0) {
      skip_reason_ = new std::string("openssl is not installed");
      return;
    }
    dir_ = new fs::path(fs::temp_directory_path() / ("superion_security_test_" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    const std::string cmd = std::string{SUPERION_MAKE_SECURITY} + " " + dir_->string() + " --extra intruder >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() {
    if (dir_ != nullptr) fs::remove_all(*dir_);
    delete dir_;
    delete skip_reason_;
    dir_ = nullptr;
    skip_reason_ = nullptr;
  }
  void SetUp() override {
    if (skip_reason_ != nullptr) GTEST_SKIP() << *skip_reason_;
  }

  // Starts the peer with identity (kOff: security off), on the loopback profile.
  static std::unique_ptr<ChildProcess> peer(const std::string& identity, const std::string& action, int domain,
                                            int count, int wait_s) {
    ::unsetenv("CYCLONEDDS_URI");
    if (identity.empty()) {
      ::unsetenv("SUPERION_DDS_SECURITY");
      ::unsetenv("SUPERION_DDS_IDENTITY");
    } else {
      ::setenv("SUPERION_DDS_SECURITY", dir_->c_str(), 1);
      ::setenv("SUPERION_DDS_IDENTITY", identity.c_str(), 1);
    }
    auto p = std::make_unique<ChildProcess>(std::vector<std::string>{
        SUPERION_SECURITY_PEER, action, std::to_string(domain), std::to_string(count), std::to_string(wait_s)});
    ::unsetenv("SUPERION_DDS_SECURITY");
    ::unsetenv("SUPERION_DDS_IDENTITY");
    return p;
  }

  // The number after "word " in the peer's output, or nothing when the line never came.
  static std::optional<int> line_value(ChildProcess& p, const std::string& word, std::chrono::milliseconds timeout) {
    const auto line = p.wait_for_line(word + " ", timeout);
    if (!line) return std::nullopt;
    return std::atoi(line->substr(line->find(word + " ") + word.size() + 1).c_str());
  }

  // A subscriber with one identity, a publisher with another; what the subscriber received.
  static int deliver(const std::string& sub_identity, const std::string& pub_identity, const char* what, int domain,
                     int count, int wait_s) {
    auto sub = peer(sub_identity, std::string{"subscribe-"} + what, domain, count, wait_s + 10);
    EXPECT_TRUE(sub->wait_for_line("ready", 20s)) << sub->output();
    auto pub = peer(pub_identity, std::string{"publish-"} + what, domain, count, wait_s);
    // Both must end cleanly: with security on, a process that left its domain to Cyclone's own
    // finalisation crashed at exit in OpenSSL (docs/design.md, "A domain goes with its last
    // participant").
    EXPECT_EQ(pub->wait_exit(std::chrono::seconds(wait_s + 20)), 0) << pub->output();
    const auto received = line_value(*sub, "received", std::chrono::seconds(wait_s + 20));
    EXPECT_TRUE(received.has_value()) << sub->output();
    EXPECT_EQ(sub->wait_exit(20s), 0) << sub->output();
    return received.value_or(-1);
  }

  static std::string* skip_reason_;
  static fs::path* dir_;
};

std::string* Security::skip_reason_ = nullptr;
fs::path* Security::dir_ = nullptr;

TEST(SecurityConfig, OffByDefaultAndTheLoopbackProfileStays) {
  ::unsetenv("SUPERION_DDS_SECURITY");
  ::unsetenv("CYCLONEDDS_URI");
  const DdsConfig c = effective_dds_config();
  EXPECT_EQ(c.xml, loopback_profile_xml());
  EXPECT_TRUE(c.security_identity.empty());
}

TEST(SecurityConfig, MissingIdentityOrFilesAreNamed) {
  ::unsetenv("CYCLONEDDS_URI");
  ::setenv("SUPERION_DDS_SECURITY", "/nonexistent/superion-security", 1);
  ::unsetenv("SUPERION_DDS_IDENTITY");
  EXPECT_THROW(
      {
        try {
          effective_dds_config();
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("SUPERION_DDS_IDENTITY"));
          throw;
        }
      },
      std::invalid_argument);
  ::setenv("SUPERION_DDS_IDENTITY", "console", 1);
  try {
    effective_dds_config();
    ADD_FAILURE() << "no error for a missing folder";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/superion-security/identity_ca.pem"));
  }
  ::setenv("SUPERION_DDS_IDENTITY", "../etc", 1);
  EXPECT_THROW(effective_dds_config(), std::invalid_argument);
  ::setenv("CYCLONEDDS_URI", "file:///etc/x.xml", 1);
  ::setenv("SUPERION_DDS_IDENTITY", "console", 1);
  EXPECT_THROW(effective_dds_config(), std::invalid_argument);
  ::unsetenv("CYCLONEDDS_URI");
  ::unsetenv("SUPERION_DDS_SECURITY");
  ::unsetenv("SUPERION_DDS_IDENTITY");
}

TEST(SecurityConfig, SecuritySectionKeepsTheLoopbackSettings) {
  const std::string xml = security_xml("/opt/sec", "console", std::string{"/usr/lib/plugins"});
  EXPECT_THAT(xml, HasSubstr("<IdentityCA>file:/opt/sec/identity_ca.pem</IdentityCA>"));
  EXPECT_THAT(xml, HasSubstr("<IdentityCertificate>file:/opt/sec/console/cert.pem</IdentityCertificate>"));
  EXPECT_THAT(xml, HasSubstr("<PrivateKey>file:/opt/sec/console/key.pem</PrivateKey>"));
  EXPECT_THAT(xml, HasSubstr("<Governance>file:/opt/sec/governance.p7s</Governance>"));
  EXPECT_THAT(xml, HasSubstr("<PermissionsCA>file:/opt/sec/permissions_ca.pem</PermissionsCA>"));
  EXPECT_THAT(xml, HasSubstr("<Permissions>file:/opt/sec/console/permissions.p7s</Permissions>"));
  EXPECT_THAT(xml, HasSubstr(R"(path="/usr/lib/plugins/libdds_security_crypto.so")"));
  EXPECT_THAT(security_xml("/opt/sec", "console", std::nullopt), HasSubstr(R"(path="dds_security_auth")"));
}

TEST_F(Security, ConfigMergesIntoTheLoopbackProfile) {
  ::unsetenv("CYCLONEDDS_URI");
  ::setenv("SUPERION_DDS_SECURITY", dir_->c_str(), 1);
  ::setenv("SUPERION_DDS_IDENTITY", "engine", 1);
  const DdsConfig c = effective_dds_config();
  ::unsetenv("SUPERION_DDS_SECURITY");
  ::unsetenv("SUPERION_DDS_IDENTITY");
  EXPECT_EQ(c.security_identity, "engine");
  EXPECT_THAT(c.describe(), HasSubstr("DDS Security as 'engine'"));
  EXPECT_THAT(c.xml, HasSubstr(R"(<NetworkInterface name="lo"/>)"));
  EXPECT_THAT(c.xml, HasSubstr("<AllowMulticast>false</AllowMulticast>"));
  EXPECT_THAT(c.xml, HasSubstr(R"(<Peer address="127.0.0.1"/>)"));
  EXPECT_THAT(c.xml, HasSubstr("/engine/permissions.p7s</Permissions>"));
}

TEST_F(Security, OffEverythingFlows) {
  EXPECT_EQ(deliver(kOff, kOff, "commands", 110, 20, 10), 20);
  EXPECT_EQ(deliver(kOff, kOff, "images", 110, 10, 10), 10);
}

TEST_F(Security, TheConsoleCommandsAnEngine) { EXPECT_EQ(deliver("engine", "console", "commands", 111, 20, 15), 20); }

TEST_F(Security, OtherIdentitiesCannotWriteCommands) {
  for (const char* who : {"recorder", "intruder", "engine"}) {
    auto sub = peer("engine", "subscribe-commands", 112, 1, 8);
    ASSERT_TRUE(sub->wait_for_line("ready", 20s)) << sub->output();
    auto pub = peer(who, "publish-commands", 112, 5, 5);
    EXPECT_TRUE(pub->wait_for_line("refused", 20s)) << who << ": " << pub->output();
    EXPECT_EQ(pub->wait_exit(10s), 3) << who << ": " << pub->output();
    EXPECT_EQ(line_value(*sub, "received", 30s), 0) << who << ": " << sub->output();
  }
}

TEST_F(Security, AnUnauthenticatedParticipantIsNotHeard) {
  // Its own writer is not checked (it has no security), the engine's side refuses it.
  EXPECT_EQ(deliver("engine", kOff, "commands", 113, 5, 6), 0);
}

TEST_F(Security, ConsoleAndRecorderSeeImagesAnUnauthenticatedReaderDoesNot) {
  EXPECT_EQ(deliver("console", "engine", "images", 114, 10, 15), 10);
  EXPECT_EQ(deliver("recorder", "engine", "images", 115, 10, 15), 10);
  EXPECT_EQ(deliver(kOff, "engine", "images", 116, 5, 6), 0);
}

TEST_F(Security, AnIntruderCannotReadImages) {
  auto sub = peer("intruder", "subscribe-images", 117, 1, 5);
  EXPECT_TRUE(sub->wait_for_line("refused", 20s)) << sub->output();
  EXPECT_EQ(sub->wait_exit(10s), 3) << sub->output();
}

TEST_F(Security, TheRecorderCannotPublishImages) {
  auto pub = peer("recorder", "publish-images", 118, 1, 5);
  EXPECT_TRUE(pub->wait_for_line("refused", 20s)) << pub->output();
}

}  // namespace
}  // namespace superion::transport
