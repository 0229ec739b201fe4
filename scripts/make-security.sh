#!/usr/bin/env bash
# Creates what DDS Security needs for a superion system (docs/security.md), in OUT_DIR:
#   identity_ca.pem          the project's identity CA (signs every identity certificate)
#   permissions_ca.pem       the permissions CA (signs governance and permissions documents)
#   governance.xml/.p7s      the domain rules, signed (S/MIME) by the permissions CA
#   <role>/cert.pem key.pem  an identity (ECDSA P-256, X.509) signed by the identity CA
#   <role>/permissions.xml/.p7s   what that identity may publish and subscribe, signed
# for the roles engine, console and recorder, plus any given with --extra NAME (an identity
# signed by the CA whose permissions grant no superion topic: a test's "intruder").
# The CA keys stay in OUT_DIR/private/: keep them off the vehicles.
# usage: make-security.sh OUT_DIR [--days N] [--extra NAME]...
set -euo pipefail

usage() { echo "usage: $0 OUT_DIR [--days N] [--extra NAME]..." >&2; exit 2; }
[ $# -ge 1 ] || usage
out=$1
shift
days=3650
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --days) days=${2:?}; shift 2 ;;
    --extra) extra+=("${2:?}"); shift 2 ;;
    *) usage ;;
  esac
done
command -v openssl >/dev/null || { echo "make-security: openssl is not installed (scripts/setup.sh)" >&2; exit 1; }
if [ -e "$out/identity_ca.pem" ]; then
  echo "make-security: $out already holds a CA; use a new folder" >&2
  exit 1
fi
mkdir -p "$out/private"
chmod 700 "$out/private"
cd "$out"

subject_base="/C=ES/O=superion"
domains_min=0
# Cyclone 0.10's access control accepts domain ids up to 230 in these documents.
domains_max=230
# A day of slack for clocks that disagree.
not_before=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; chmod 600 "$1"; }

# A self-signed CA certificate.
make_ca() {  # key cert common-name
  new_key "$1"
  openssl req -x509 -new -key "$1" -out "$2" -days "$days" -sha256 -subj "$subject_base/CN=$3" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign"
}

# S/MIME signature by the permissions CA, the format Cyclone DDS's access control reads.
sign() { openssl smime -sign -in "$1" -text -out "$2" -signer permissions_ca.pem -inkey private/permissions_ca_key.pem; }

make_ca private/identity_ca_key.pem identity_ca.pem "superion identity CA"
make_ca private/permissions_ca_key.pem permissions_ca.pem "superion permissions CA"

# --- governance: the same for every participant -------------------------------------------------
# Every participant must authenticate; discovery, liveliness and every RTPS message are
# protected; camera images, clouds and operator commands are encrypted end to end; every topic
# is under read and write access control (the permissions below).
topic_rule() {  # expression data-protection
  cat <<EOF
      <topic_rule>
        <topic_expression>$1</topic_expression>
        <enable_discovery_protection>true</enable_discovery_protection>
        <enable_liveliness_protection>true</enable_liveliness_protection>
        <enable_read_access_control>true</enable_read_access_control>
        <enable_write_access_control>true</enable_write_access_control>
        <metadata_protection_kind>SIGN</metadata_protection_kind>
        <data_protection_kind>$2</data_protection_kind>
      </topic_rule>
EOF
}
{
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domains_min</min><max>$domains_max</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
EOF
  topic_rule "rt/superion/auv/camera/*" ENCRYPT
  topic_rule "rt/superion/hrov/cloud" ENCRYPT
  topic_rule "rt/superion/operator/*" ENCRYPT
  topic_rule "rt/superion/selfcheck/image" ENCRYPT
  topic_rule "*" SIGN
  cat <<EOF
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} >governance.xml
sign governance.xml governance.p7s

# --- identities and their permissions -----------------------------------------------------------
topics_xml() { for t in "$@"; do echo "              <topic>$t</topic>"; done; }
# A grant: one allow rule (publish list, subscribe list), default DENY for everything else.
write_permissions() {  # file subject publish-topics... -- subscribe-topics...
  local file=$1 subject=$2
  shift 2
  local pub=() sub=() into=pub
  for t in "$@"; do
    if [ "$t" = "--" ]; then into=sub; continue; fi
    if [ $into = pub ]; then pub+=("$t"); else sub+=("$t"); fi
  done
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$(basename "$(dirname "$file")")">
      <subject_name>$subject</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>$domains_min</min><max>$domains_max</max></id_range></domains>
EOF
    if [ ${#pub[@]} -gt 0 ]; then
      echo "        <publish><topics>"; topics_xml "${pub[@]}"; echo "        </topics></publish>"
    fi
    if [ ${#sub[@]} -gt 0 ]; then
      echo "        <subscribe><topics>"; topics_xml "${sub[@]}"; echo "        </topics></subscribe>"
    fi
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$file"
}

make_identity() {  # role publish... -- subscribe...
  local role=$1
  shift
  mkdir -p "$role"
  new_key "$role/key.pem"
  openssl req -new -key "$role/key.pem" -out "$role/cert.csr" -subj "$subject_base/CN=$role"
  openssl x509 -req -in "$role/cert.csr" -CA identity_ca.pem -CAkey private/identity_ca_key.pem \
    -CAcreateserial -CAserial private/identity_ca.srl -days "$days" -sha256 -out "$role/cert.pem" 2>/dev/null
  rm "$role/cert.csr"
  local subject
  subject=$(openssl x509 -noout -subject -nameopt RFC2253 -in "$role/cert.pem" | sed 's/^subject=//')
  write_permissions "$role/permissions.xml" "$subject" "$@"
  sign "$role/permissions.xml" "$role/permissions.p7s"
  echo "make-security: $role ($subject)"
}

# Engines (and the vehicle's drivers and simulator, which run on the vehicle computer): publish
# the vehicles' topics, never operator commands; subscribe to everything, commands included.
make_identity engine \
  "rt/superion/auv/*" "rt/superion/hrov/*" "rt/superion/health/*" "rt/superion/sim/*" \
  "rt/superion/operator/command_ack" "rt/superion/selfcheck/*" \
  -- "rt/superion/*"
# The operator console: the only identity that may publish operator commands (ROIs, servo,
# grasp confirmation, e-stop all travel as commands); it sees every topic.
make_identity console "rt/superion/operator/command" -- "rt/superion/*"
# The recorder only listens.
make_identity recorder -- "rt/superion/*"
for name in "${extra[@]}"; do
  make_identity "$name" "rt/${name}/*" -- "rt/${name}/*"
done
echo "make-security: wrote $out (CA keys in $out/private)"
