#!/usr/bin/env bash
# deploy/security/make_pki.sh as a user runs it: one command makes the PKI; a rerun keeps every
# key and certificate; --rotate replaces the identities' keys and certificates but keeps the CAs;
# --rotate-ca replaces the CAs too; private keys are mode 0600 and the folders 0700; the signed
# documents verify against the permissions CA; a bad call exits 2 with a usage line.
# CA keys (issue 21, item 1): they are in the CA folder beside the station folder (<pki>_ca, or
# --ca-dir), never in the station folder; a --ca-dir inside the station folder is refused; a PKI
# of the earlier layout has its CA keys moved out. Revocation (item 2): a fresh PKI has an empty
# CRL signed by the identity CA; --rotate revokes every replaced certificate; --revoke NAME revokes
# NAME's and gives it a new key; --revoke of a name no longer in the deployment removes its files.
# Usage: make_pki_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source_dir="$1"
work="$2"
make_pki="$source_dir/deploy/security/make_pki.sh"
deployment="$source_dir/config/deployments/local.yaml"
pki="$work/pki"
ca="$work/pki_ca"
rm -rf "$work"
mkdir -p "$work"
failures=0
passes=0
check() {  # check DESCRIPTION COMMAND...
  local what="$1"
  shift
  if "$@" >/dev/null 2>&1; then
    echo "PASS $what"
    passes=$((passes + 1))
  else
    echo "FAIL $what"
    failures=$((failures + 1))
  fi
}
digest() { sha256sum "$@" | awk '{print $1}' | tr '\n' ' '; }

serial() { openssl x509 -in "$1" -noout -serial | cut -d= -f2; }
revoked() {  # revoked SERIAL: the station folder's CRL lists it
  openssl crl -in "$pki/identity_crl.pem" -noout -text | grep -q "Serial Number: $1"
}

"$make_pki" "$pki" --deployment "$deployment" >"$work/first.log" 2>&1
keys=("$ca"/identity_ca.key "$ca"/permissions_ca.key "$pki"/identities/*/key.pem)
check "keys made (${#keys[@]})" test "${#keys[@]}" -ge 8
check "private keys are mode 0600" bash -c 'for k in "$@"; do [ "$(stat -c %a "$k")" = 600 ] || exit 1; done' _ "${keys[@]}"
check "the PKI folder is mode 0700" test "$(stat -c %a "$pki")" = 700
check "the CA folder is mode 0700" test "$(stat -c %a "$ca")" = 700
check "no CA private key in the station folder" \
  bash -c '! ls "$1"/*.key >/dev/null 2>&1 && ! grep -rlq "PRIVATE KEY" "$1"/*.pem "$1"/*.p7s' _ "$pki"
check "the CA keys are in the CA folder beside it (<pki>_ca)" test -f "$ca/identity_ca.key" -a -f "$ca/permissions_ca.key"
check "the station folder has the CA certificates" \
  cmp -s "$pki/identity_ca.pem" "$ca/identity_ca.pem"
check "a fresh PKI has a CRL signed by the identity CA" \
  openssl crl -in "$pki/identity_crl.pem" -CAfile "$pki/identity_ca.pem" -noout
check "the fresh CRL revokes nothing" bash -c '! openssl crl -in "$1" -noout -text | grep -q "Serial Number"' _ "$pki/identity_crl.pem"
set +e
"$make_pki" "$work/inside" --deployment "$deployment" --ca-dir "$work/inside/ca" >"$work/inside.log" 2>&1
inside_status=$?
set -e
check "a --ca-dir inside the station folder is refused (exit 2)" \
  bash -c "[ $inside_status -eq 2 ] && grep -q 'must be apart' '$work/inside.log' && [ ! -e '$work/inside/ca' ]"
check "governance verifies against the permissions CA" \
  openssl smime -verify -in "$pki/governance.p7s" -CAfile "$pki/permissions_ca.pem" -out /dev/null
check "slave permissions verify against the permissions CA" \
  openssl smime -verify -in "$pki/identities/slave/permissions.p7s" -CAfile "$pki/permissions_ca.pem" -out /dev/null
check "slave certificate verifies against the identity CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"

before_keys="$(digest "${keys[@]}")"
before_ca_keys="$(digest "$ca"/identity_ca.key "$ca"/permissions_ca.key)"
before_identity_ca_key="$(digest "$ca"/identity_ca.key)"
before_slave_key="$(digest "$pki"/identities/slave/key.pem)"
before_slave_serial="$(serial "$pki/identities/slave/cert.pem")"
before_master_serial="$(serial "$pki/identities/master/cert.pem")"
before_certs="$(digest "$pki"/identity_ca.pem "$pki"/identities/*/cert.pem)"
"$make_pki" "$pki" --deployment "$deployment" >"$work/rerun.log" 2>&1
check "a rerun keeps every key" test "$(digest "${keys[@]}")" = "$before_keys"
check "a rerun keeps every certificate" test "$(digest "$pki"/identity_ca.pem "$pki"/identities/*/cert.pem)" = "$before_certs"
check "a rerun revokes nothing" bash -c '! openssl crl -in "$1" -noout -text | grep -q "Serial Number"' _ "$pki/identity_crl.pem"

"$make_pki" "$pki" --deployment "$deployment" --rotate >"$work/rotate.log" 2>&1
check "--rotate keeps the CA keys" test "$(digest "$ca"/identity_ca.key "$ca"/permissions_ca.key)" = "$before_ca_keys"
check "--rotate replaces the slave key" test "$(digest "$pki"/identities/slave/key.pem)" != "$before_slave_key"
check "rotated slave certificate verifies against the same identity CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"
check "--rotate revokes the replaced slave certificate (CRL)" revoked "$before_slave_serial"
check "--rotate revokes the replaced master certificate (CRL)" revoked "$before_master_serial"
check "the rotated slave certificate is not revoked" \
  openssl verify -crl_check -CRLfile "$pki/identity_crl.pem" -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"
check "the CRL still verifies against the identity CA" \
  openssl crl -in "$pki/identity_crl.pem" -CAfile "$pki/identity_ca.pem" -noout

console_serial="$(serial "$pki/identities/console/cert.pem")"
console_key="$(digest "$pki"/identities/console/key.pem)"
"$make_pki" "$pki" --deployment "$deployment" --revoke console >"$work/revoke.log" 2>&1
check "--revoke console lists its certificate in the CRL" revoked "$console_serial"
check "--revoke console gives it a new key and certificate" \
  bash -c "[ '$(digest "$pki"/identities/console/key.pem)' != '$console_key' ] && \
           [ \"\$(openssl x509 -in '$pki/identities/console/cert.pem' -noout -serial | cut -d= -f2)\" != '$console_serial' ]"
check "--revoke console leaves the slave's certificate valid" \
  openssl verify -crl_check -CRLfile "$pki/identity_crl.pem" -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"
printf 'base: %s\ntransport:\n  security:\n    identities:\n      retired: observer\n' "$deployment" >"$work/with_retired.yaml"
"$make_pki" "$pki" --deployment "$work/with_retired.yaml" >/dev/null 2>&1
retired_serial="$(serial "$pki/identities/retired/cert.pem")"
"$make_pki" "$pki" --deployment "$deployment" --revoke retired >"$work/revoke_retired.log" 2>&1
check "--revoke of a station no longer in the deployment revokes it" revoked "$retired_serial"
check "... and removes its key, certificate and permissions" \
  bash -c "[ ! -e '$pki/identities/retired/key.pem' ] && [ ! -e '$pki/identities/retired/cert.pem' ] && \
           [ ! -e '$pki/identities/retired/permissions.p7s' ]"
set +e
"$make_pki" "$pki" --deployment "$deployment" --revoke nobody >"$work/revoke_nobody.log" 2>&1
nobody_status=$?
set -e
check "--revoke of a name without certificate: exit 2" test "$nobody_status" -eq 2

"$make_pki" "$pki" --deployment "$deployment" --rotate-ca >"$work/rotate_ca.log" 2>&1
check "--rotate-ca replaces the identity CA key" test "$(digest "$ca"/identity_ca.key)" != "$before_identity_ca_key"
check "after --rotate-ca the slave certificate verifies against the new CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"
check "after --rotate-ca the CRL is the new CA's" openssl crl -in "$pki/identity_crl.pem" -CAfile "$pki/identity_ca.pem" -noout

# A PKI of the earlier layout (CA keys in the station folder): a rerun moves them out.
old="$work/old_layout"
"$make_pki" "$old" --deployment "$deployment" >/dev/null 2>&1
mv "$work/old_layout_ca/identity_ca.key" "$work/old_layout_ca/permissions_ca.key" "$old/"
old_ca_key="$(digest "$old/identity_ca.key")"
"$make_pki" "$old" --deployment "$deployment" >"$work/old_layout.log" 2>&1
check "a rerun moves CA keys out of an old-layout station folder" \
  bash -c "[ ! -e '$old/identity_ca.key' ] && [ ! -e '$old/permissions_ca.key' ] && \
           [ '$(digest "$work/old_layout_ca/identity_ca.key" 2>/dev/null)' = '$old_ca_key' ]"

set +e
"$make_pki" >"$work/usage.log" 2>&1
usage_status=$?
set -e
check "no arguments: exit 2 with a usage line" bash -c "[ $usage_status -eq 2 ] && grep -q usage '$work/usage.log'"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
