#include "superion/transport/dds_config.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "loopback_profile.h"  // generated from config/cyclonedds-loopback.xml

namespace superion::transport {
namespace {

namespace fs = std::filesystem;

// An environment variable, or nothing when unset or blank.
std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || std::string_view{v}.find_first_not_of(" \t\r\n") == std::string_view::npos) return std::nullopt;
  return std::string{v};
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string file_uri(const fs::path& p) { return xml_escaped("file:" + p.string()); }

std::string library(const std::optional<std::string>& dir, const char* name, const char* init, const char* fini) {
  // Cyclone 0.10 dlopens path as given when it holds a folder, else lib<path>.so on its search
  // path (Debian's build adds /usr/lib/<arch>/libddsc0debian to it).
  const std::string path = dir ? (fs::path{*dir} / ("lib" + std::string{name} + ".so")).string() : name;
  return "<Library path=\"" + xml_escaped(path) + "\" initFunction=\"" + init + "\" finalizeFunction=\"" + fini + "\"/>";
}

// An identity name is a folder of the security directory: letters, digits, '-', '_' only.
bool valid_identity(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

// The profile with the security section added to its Domain element.
std::string with_security(const std::string& profile, const std::string& security) {
  const auto end = profile.rfind("</Domain>");
  if (end == std::string::npos) throw std::logic_error("the loopback profile has no </Domain>");
  return profile.substr(0, end) + security + "\n  " + profile.substr(end);
}

}  // namespace

const std::string& loopback_profile_xml() {
  static const std::string xml{kLoopbackProfileXml};
  return xml;
}

std::optional<std::string> security_plugin_dir() {
  if (auto dir = env("SUPERION_DDS_SECURITY_PLUGINS")) return dir;
  for (const char* dir : {"/usr/lib/x86_64-linux-gnu/libddsc0debian", "/usr/lib/aarch64-linux-gnu/libddsc0debian",
                          "/usr/local/lib", "/usr/lib/x86_64-linux-gnu", "/usr/lib"}) {
    std::error_code ec;
    if (fs::exists(fs::path{dir} / "libdds_security_auth.so", ec)) return std::string{dir};
  }
  return std::nullopt;
}

std::string security_xml(const std::string& security_dir, const std::string& identity,
                         const std::optional<std::string>& plugin_dir) {
  const fs::path dir = fs::absolute(security_dir);
  const fs::path id = dir / identity;
  return "    <Security>\n"
         "      <Authentication>\n"
         "        " + library(plugin_dir, "dds_security_auth", "init_authentication", "finalize_authentication") + "\n"
         "        <IdentityCA>" + file_uri(dir / "identity_ca.pem") + "</IdentityCA>\n"
         "        <IdentityCertificate>" + file_uri(id / "cert.pem") + "</IdentityCertificate>\n"
         "        <PrivateKey>" + file_uri(id / "key.pem") + "</PrivateKey>\n"
         "      </Authentication>\n"
         "      <AccessControl>\n"
         "        " + library(plugin_dir, "dds_security_ac", "init_access_control", "finalize_access_control") + "\n"
         "        <Governance>" + file_uri(dir / "governance.p7s") + "</Governance>\n"
         "        <PermissionsCA>" + file_uri(dir / "permissions_ca.pem") + "</PermissionsCA>\n"
         "        <Permissions>" + file_uri(id / "permissions.p7s") + "</Permissions>\n"
         "      </AccessControl>\n"
         "      <Cryptographic>\n"
         "        " + library(plugin_dir, "dds_security_crypto", "init_crypto", "finalize_crypto") + "\n"
         "      </Cryptographic>\n"
         "    </Security>";
}

DdsConfig effective_dds_config() {
  // Blank counts as unset: Cyclone would read nothing from it and fall back to its defaults.
  const auto uri = env("CYCLONEDDS_URI");
  const auto security_dir = env("SUPERION_DDS_SECURITY");
  if (!security_dir) {
    if (uri) return {DdsConfig::Source::environment, *uri, ""};
    return {DdsConfig::Source::builtin_loopback, loopback_profile_xml(), ""};
  }
  if (uri) {
    throw std::invalid_argument("SUPERION_DDS_SECURITY and CYCLONEDDS_URI are both set: a deployment profile "
                                "carries its own <Security> section (docs/security.md); unset one of them");
  }
  const std::string identity = env("SUPERION_DDS_IDENTITY").value_or("");
  if (!valid_identity(identity)) {
    throw std::invalid_argument("SUPERION_DDS_SECURITY is set: SUPERION_DDS_IDENTITY='" + identity +
                                "' must name an identity of " + *security_dir + " (engine, console, recorder, ...)");
  }
  const fs::path dir{*security_dir};
  for (const fs::path& f : {dir / "identity_ca.pem", dir / "permissions_ca.pem", dir / "governance.p7s",
                            dir / identity / "cert.pem", dir / identity / "key.pem", dir / identity / "permissions.p7s"}) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) {
      throw std::invalid_argument("SUPERION_DDS_SECURITY: " + f.string() +
                                  " is missing (make the folder with scripts/make-security.sh)");
    }
  }
  return {DdsConfig::Source::builtin_loopback,
          with_security(loopback_profile_xml(), security_xml(*security_dir, identity, security_plugin_dir())),
          identity};
}

std::string DdsConfig::describe() const {
  std::string text = source == Source::environment ? "CYCLONEDDS_URI=" + xml
                                                   : std::string{"built-in loopback profile (lo, no multicast)"};
  if (!security_identity.empty()) text += ", DDS Security as '" + security_identity + "'";
  return text;
}

int default_domain_id() {
  const char* text = std::getenv("SUPERION_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 232) {
    throw std::invalid_argument(std::string{"SUPERION_DOMAIN_ID='"} + text +
                                "': expected a whole number from 0 to 232");
  }
  return static_cast<int>(value);
}

}  // namespace superion::transport
