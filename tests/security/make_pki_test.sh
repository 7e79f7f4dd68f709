#!/usr/bin/env bash
# deploy/security/make_pki.sh as a user runs it: one command makes the PKI; a rerun keeps every
# key and certificate; --rotate replaces the identities' keys and certificates but keeps the CAs;
# --rotate-ca replaces the CAs too; private keys are mode 0600 and the folder 0700; the signed
# documents verify against the permissions CA; a bad call exits 2 with a usage line.
# Usage: make_pki_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source_dir="$1"
work="$2"
make_pki="$source_dir/deploy/security/make_pki.sh"
deployment="$source_dir/config/deployments/local.yaml"
pki="$work/pki"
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

"$make_pki" "$pki" --deployment "$deployment" >"$work/first.log" 2>&1
keys=("$pki"/identity_ca.key "$pki"/permissions_ca.key "$pki"/identities/*/key.pem)
check "keys made (${#keys[@]})" test "${#keys[@]}" -ge 7
check "private keys are mode 0600" bash -c 'for k in "$@"; do [ "$(stat -c %a "$k")" = 600 ] || exit 1; done' _ "${keys[@]}"
check "the PKI folder is mode 0700" test "$(stat -c %a "$pki")" = 700
check "governance verifies against the permissions CA" \
  openssl smime -verify -in "$pki/governance.p7s" -CAfile "$pki/permissions_ca.pem" -out /dev/null
check "slave permissions verify against the permissions CA" \
  openssl smime -verify -in "$pki/identities/slave/permissions.p7s" -CAfile "$pki/permissions_ca.pem" -out /dev/null
check "slave certificate verifies against the identity CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"

before_keys="$(digest "${keys[@]}")"
before_ca_keys="$(digest "$pki"/identity_ca.key "$pki"/permissions_ca.key)"
before_identity_ca_key="$(digest "$pki"/identity_ca.key)"
before_slave_key="$(digest "$pki"/identities/slave/key.pem)"
before_certs="$(digest "$pki"/identity_ca.pem "$pki"/identities/*/cert.pem)"
"$make_pki" "$pki" --deployment "$deployment" >"$work/rerun.log" 2>&1
check "a rerun keeps every key" test "$(digest "${keys[@]}")" = "$before_keys"
check "a rerun keeps every certificate" test "$(digest "$pki"/identity_ca.pem "$pki"/identities/*/cert.pem)" = "$before_certs"

"$make_pki" "$pki" --deployment "$deployment" --rotate >"$work/rotate.log" 2>&1
check "--rotate keeps the CA keys" test "$(digest "$pki"/identity_ca.key "$pki"/permissions_ca.key)" = "$before_ca_keys"
check "--rotate replaces the slave key" test "$(digest "$pki"/identities/slave/key.pem)" != "$before_slave_key"
check "rotated slave certificate verifies against the same identity CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"

"$make_pki" "$pki" --deployment "$deployment" --rotate-ca >"$work/rotate_ca.log" 2>&1
check "--rotate-ca replaces the identity CA key" test "$(digest "$pki"/identity_ca.key)" != "$before_identity_ca_key"
check "after --rotate-ca the slave certificate verifies against the new CA" \
  openssl verify -CAfile "$pki/identity_ca.pem" "$pki/identities/slave/cert.pem"

set +e
"$make_pki" >"$work/usage.log" 2>&1
usage_status=$?
set -e
check "no arguments: exit 2 with a usage line" bash -c "[ $usage_status -eq 2 ] && grep -q usage '$work/usage.log'"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
