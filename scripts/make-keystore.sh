#!/usr/bin/env bash
# Builds a DDS Security keystore for naoxcs with openssl: one CA (it is both the identity CA and
# the permissions CA), an identity (private key + certificate) per participant, the governance
# document and one permissions document per identity, both S/MIME-signed by the CA as Cyclone
# DDS's access-control plugin requires. See docs/security.md.
#
#   scripts/make-keystore.sh DIR [WATCHER...]
#
# Identities: "server" (naoxcs-server), "controller" (the one client that may move the head) and
# "watcher" plus any WATCHER names given (read-only consoles). DIR must not exist yet or be empty.
# Environment: NAOXCS_KEYSTORE_DAYS (default 365) is how long certificates and permissions last.
set -euo pipefail

usage() { echo "usage: $0 DIR [WATCHER...]" >&2; exit 2; }
[ $# -ge 1 ] || usage
case "$1" in -h|--help) usage ;; esac
dir=$1
shift
watchers=(watcher "$@")
days=${NAOXCS_KEYSTORE_DAYS:-365}
[[ "$days" =~ ^[1-9][0-9]{0,4}$ ]] || { echo "error: NAOXCS_KEYSTORE_DAYS must be 1..99999, got '$days'" >&2; exit 2; }
for name in "${watchers[@]}"; do
  [[ "$name" =~ ^[a-z0-9][a-z0-9-]{0,31}$ ]] || { echo "error: identity name '$name' must match [a-z0-9][a-z0-9-]*" >&2; exit 2; }
  case "$name" in server|controller) echo "error: '$name' is not a watcher name" >&2; exit 2 ;; esac
done
command -v openssl >/dev/null || { echo "error: openssl is not installed (Debian package openssl)" >&2; exit 1; }
if [ -e "$dir" ] && [ -n "$(ls -A "$dir")" ]; then
  echo "error: $dir exists and is not empty; refusing to overwrite a keystore" >&2
  exit 1
fi

# Build in a sibling temporary folder and rename at the end: a failed run leaves no half keystore.
parent=$(dirname "$dir")
mkdir -p "$parent"
work=$(mktemp -d "$parent/.keystore.XXXXXX")
trap 'rm -rf "$work"' EXIT
umask 077

log=$work/openssl.log
ossl() { openssl "$@" 2>>"$log" || { cat "$log" >&2; echo "error: openssl $1 failed" >&2; exit 1; }; }

# The DDS domains every document covers: all of them (0-230 is DDS's valid range).
domains='<domains><id_range><min>0</min><max>230</max></id_range></domains>'

# --- the CA -----------------------------------------------------------------------------------
ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$work/ca.key.pem"
ossl req -x509 -new -key "$work/ca.key.pem" -out "$work/ca.pem" -days "$((days * 10))" \
  -subj "/O=naoxcs/CN=naoxcs CA" \
  -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature

sign() {  # sign IN.xml OUT.p7s: S/MIME (multipart/signed, signer certificate included)
  ossl smime -sign -in "$1" -text -out "$2" -signer "$work/ca.pem" -inkey "$work/ca.key.pem"
}

# --- governance -------------------------------------------------------------------------------
# Discovery and liveliness of protected topics are encrypted; only authenticated participants
# join; every naoxcs topic is access-controlled. Frames and requests are encrypted; state and
# status are signed (integrity, not secrecy: a head angle is not a secret, but a forged one is
# harmful). Anything else is denied by the permissions' default.
topic_rule() {  # topic_rule EXPRESSION DATA_PROTECTION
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
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
EOF
  for topic in camera head_command speech environment_change; do
    topic_rule "naoxcs/$topic" ENCRYPT
  done
  for topic in head_state server_status learning_progress; do
    topic_rule "naoxcs/$topic" SIGN
  done
  topic_rule "*" ENCRYPT
  cat <<EOF
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} >"$work/governance.xml"
sign "$work/governance.xml" "$work/governance.p7s"

# --- identities and their permissions ---------------------------------------------------------
topics_xml() {  # topics_xml NAME...: a <topics> element listing naoxcs/NAME...
  printf '<topics>'
  local t
  for t in "$@"; do printf '<topic>naoxcs/%s</topic>' "$t"; done
  printf '</topics>'
}
identity() {  # identity NAME "PUBLISHED TOPICS" "SUBSCRIBED TOPICS"
  local name=$1 key=$work/$1.key.pem cert=$work/$1.cert.pem
  ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$key"
  ossl req -new -key "$key" -subj "/O=naoxcs/CN=$name" -out "$work/$name.csr"
  ossl x509 -req -in "$work/$name.csr" -CA "$work/ca.pem" -CAkey "$work/ca.key.pem" \
    -set_serial "0x$(openssl rand -hex 12)" -days "$days" -out "$cert"
  rm "$work/$name.csr"
  local subject not_before not_after
  subject=$(openssl x509 -noout -subject -nameopt RFC2253 -in "$cert")
  subject=${subject#subject=}
  not_before=$(date -u -d '-1 hour' +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  local publish='' subscribe=''
  # shellcheck disable=SC2086  # the topic lists are space-separated on purpose
  [ -n "$2" ] && publish="<publish>$(topics_xml $2)<partitions><partition>*</partition></partitions></publish>"
  # shellcheck disable=SC2086
  [ -n "$3" ] && subscribe="<subscribe>$(topics_xml $3)<partitions><partition>*</partition></partitions></subscribe>"
  cat >"$work/$name.permissions.xml" <<EOF
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="naoxcs-$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        $domains
        $publish
        $subscribe
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$work/$name.permissions.xml" "$work/$name.permissions.p7s"
}

readonly_topics="camera head_state server_status learning_progress"
identity server "camera head_state server_status" "head_command speech environment_change"
identity controller "head_command speech environment_change learning_progress" "$readonly_topics"
for name in "${watchers[@]}"; do
  identity "$name" "" "$readonly_topics"
done

rm -f "$log"
# Everything may be read by its owner only; the CA key is what lets someone mint identities.
chmod 600 "$work"/*
if [ -d "$dir" ]; then rmdir "$dir"; fi
mv "$work" "$dir"
chmod 700 "$dir"
trap - EXIT
echo "keystore written to $dir: identities server controller ${watchers[*]}"
echo "keep $dir/ca.key.pem off the robot and the lab machines once the keystore is distributed" >&2
