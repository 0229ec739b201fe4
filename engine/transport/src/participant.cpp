#include "superion/transport/participant.h"

#include <dds/dds.h>

#include <map>
#include <mutex>

#include "superion/transport/dds_config.h"
#include "superion/transport/errors.h"

namespace superion::transport {
namespace {

// The domains this process's participants are on. A domain is created with the loopback profile
// before its first participant, unless the environment names a configuration (Cyclone then
// reads CYCLONEDDS_URI itself and makes an implicit domain that goes with its last participant).
//
// A domain created here is deleted with its last participant, not left to the end of the
// process: deleting a participant leaves work to Cyclone's garbage-collector thread (with DDS
// Security, the crypto plugin's clean-up, which calls OpenSSL), and a domain still alive when
// main returns goes only at Cyclone's own finalisation, after the exit handlers. OpenSSL's exit
// handler then frees its locks while the gc thread still uses them: a crash or use-after-free at
// exit (seen under AddressSanitizer). dds_delete of the domain waits for that thread to finish.
struct DomainUse {
  dds_entity_t handle = 0;  // 0: not ours to delete (implicit, or made by someone else)
  int participants = 0;
};

std::mutex domains_mutex;
std::map<int, DomainUse> domains;

void acquire_domain(int domain_id) {
  const std::lock_guard lock(domains_mutex);
  auto it = domains.find(domain_id);
  if (it == domains.end()) {
    DomainUse use;
    const DdsConfig config = effective_dds_config();
    if (config.source != DdsConfig::Source::environment) {
      const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.xml.c_str());
      if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
        throw DdsError("creating DDS domain " + std::to_string(domain_id) + " with the loopback profile", domain);
      }
      use.handle = domain > 0 ? domain : 0;
    }
    it = domains.emplace(domain_id, use).first;
  }
  ++it->second.participants;
}

void release_domain(int domain_id) {
  const std::lock_guard lock(domains_mutex);
  const auto it = domains.find(domain_id);
  if (it == domains.end() || --it->second.participants > 0) return;
  if (it->second.handle > 0) dds_delete(it->second.handle);
  domains.erase(it);
}

}  // namespace

Participant::Participant(int domain_id, const std::string& name) : domain_id_(domain_id) {
  if (domain_id < 0 || domain_id > 232) {
    throw DdsError("domain id " + std::to_string(domain_id) + " is outside 0..232",
                   DDS_RETCODE_BAD_PARAMETER);
  }
  acquire_domain(domain_id);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, name.c_str());
  handle_ = dds_create_participant(static_cast<dds_domainid_t>(domain_id), qos, nullptr);
  dds_delete_qos(qos);
  if (handle_ < 0) {
    release_domain(domain_id);
    throw DdsError("creating participant '" + name + "' on domain " + std::to_string(domain_id),
                   handle_);
  }
}

Participant::~Participant() {
  dds_delete(handle_);
  release_domain(domain_id_);
}

}  // namespace superion::transport
