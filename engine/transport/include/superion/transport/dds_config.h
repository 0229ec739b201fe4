#pragma once
// The one place that decides the Cyclone DDS configuration of every superion process.
// CYCLONEDDS_URI, when set and not empty, is the deployment's choice and is used as it is;
// otherwise the built-in loopback profile (config/cyclonedds-loopback.xml: interface lo,
// multicast off, unicast discovery to 127.0.0.1) applies. Nothing ever starts on Cyclone's
// default configuration, which would multicast on every interface.
//
// DDS Security is opt-in (docs/security.md): SUPERION_DDS_SECURITY names a folder made by
// scripts/make-security.sh and SUPERION_DDS_IDENTITY the identity in it (engine, console,
// recorder, ...). Both set: the loopback profile gets a <Security> section with that identity,
// the project's CAs, the governance and the identity's permissions, and the three plugins.

#include <optional>
#include <string>

namespace superion::transport {

struct DdsConfig {
  enum class Source { environment, builtin_loopback };
  Source source = Source::builtin_loopback;
  std::string xml;  // the configuration text (the URI/XML from the environment, or the profile)
  std::string security_identity;  // "" when DDS Security is off; else the identity's folder
  [[nodiscard]] std::string describe() const;
};

// The configuration a participant created now would use. Reads the environment each call.
// Throws std::invalid_argument naming the variable or file when security is asked for but cannot
// be set up (no identity given, a file missing, or CYCLONEDDS_URI set as well).
DdsConfig effective_dds_config();

// The built-in loopback profile, as compiled in from config/cyclonedds-loopback.xml.
const std::string& loopback_profile_xml();

// Where the security plugins are: SUPERION_DDS_SECURITY_PLUGINS when set, else the first folder
// holding libdds_security_auth.so among Debian's libddsc0debian folder and the usual library
// folders. Nothing when none is found (Cyclone then looks the plugins up by library name).
std::optional<std::string> security_plugin_dir();

// The <Security> element for identity in security_dir (absolute file: URIs), plugins from
// plugin_dir or, without one, by library name.
std::string security_xml(const std::string& security_dir, const std::string& identity,
                         const std::optional<std::string>& plugin_dir);

// Default domain id of superion processes: SUPERION_DOMAIN_ID when set (0..232), else 0.
// Throws std::invalid_argument naming the variable when it is set but malformed.
int default_domain_id();

}  // namespace superion::transport
