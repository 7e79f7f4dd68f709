#!/usr/bin/env bash
# Makes the DDS Security PKI of one deployment (docs/security.md):
#   an identity CA and a separate permissions CA (Fast DDS 2.9.1 lets a participant sign its own
#   permissions when one CA does both), a private key and certificate per station identity, the
#   governance and per-identity permissions documents, signed by the permissions CA (S/MIME), and
#   the identity CA's certificate revocation list (CRL).
# Two folders: the station folder OUT_DIR (what the stations read: CA certificates, CRL,
# governance, identities/NAME/{cert,key,permissions}) and the CA folder (the CA private keys and
# the revocation database), which is never inside the station folder and which no deployment
# points at: on real systems it stays on the offline machine that makes the PKI.
# What to make is read from the deployment's transport.security section: protection (encrypt or
# sign), purpose, domains, topic_prefix, identities (station name: role) and the file names.
# Rerunning keeps existing keys; certificates are re-issued only when missing, issued by another
# CA, or within 7 days of expiry (the replaced one is revoked); governance, permissions and the
# CRL are always rewritten and re-signed.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: deploy/security/make_pki.sh OUT_DIR --deployment FILE [--ca-dir DIR] [--rotate] [--rotate-ca]
                                   [--revoke NAME]... [--days N] [--ca-days N] [--crl-days N]

  OUT_DIR            the station folder: what every station of the deployment reads (made mode
                     0700; keys are mode 0600). Never commit it.
  --deployment FILE  deployment file whose transport.security section says what to make
  --ca-dir DIR       where the CA private keys and the revocation database go (default: the
                     folder OUT_DIR_ca beside OUT_DIR, e.g. build/pki/local_ca for build/pki/local).
                     Must not be inside OUT_DIR or inside the deployment's pki_dir. Keep it offline.
  --rotate           new private keys and certificates for every identity (CAs kept); the
                     replaced certificates are revoked (in the CRL)
  --rotate-ca        new CAs as well (every identity is re-issued; old certificates stop working)
  --revoke NAME      revoke NAME's certificate (in the CRL); NAME gets a new key and certificate if
                     it is still an identity of the deployment, else its files are removed
  --days N           validity of identity certificates and permissions, days (default 365)
  --ca-days N        validity of new CA certificates, days (default 3650)
  --crl-days N       validity of the CRL (its next update), days (default 365): rerun make_pki.sh
                     and copy the CRL to the stations before then, or they refuse to start
  -h, --help         this text
USAGE
}

out="" ca_dir="" deployment="" rotate=0 rotate_ca=0 days=365 ca_days=3650 crl_days=365
revoke=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --deployment) deployment="${2:?--deployment needs a file}"; shift 2 ;;
    --ca-dir) ca_dir="${2:?--ca-dir needs a folder}"; shift 2 ;;
    --rotate) rotate=1; shift ;;
    --rotate-ca) rotate=1; rotate_ca=1; shift ;;
    --revoke) revoke+=("${2:?--revoke needs a station name}"); shift 2 ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    --ca-days) ca_days="${2:?--ca-days needs a number}"; shift 2 ;;
    --crl-days) crl_days="${2:?--crl-days needs a number}"; shift 2 ;;
    -*) echo "make_pki: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *) [[ -z "$out" ]] || { echo "make_pki: more than one OUT_DIR" >&2; exit 2; }; out="$1"; shift ;;
  esac
done
[[ -n "$out" && -n "$deployment" ]] || { usage >&2; exit 2; }
[[ -f "$deployment" ]] || { echo "make_pki: deployment file '$deployment' does not exist" >&2; exit 2; }
for n in "$days" "$ca_days" "$crl_days"; do
  [[ "$n" =~ ^[0-9]+$ && "$n" -ge 1 ]] || { echo "make_pki: '$n' is not a positive number of days" >&2; exit 2; }
done
command -v openssl >/dev/null || { echo "make_pki: openssl is not installed (apt-get install openssl)" >&2; exit 1; }

here="$(cd "$(dirname "$0")" && pwd)"
docs=("/usr/bin/python3" "$here/pki_documents.py")
plan="$("${docs[@]}" plan "$deployment")"

declare -A file
identities=()
pki_dir=""
while read -r key rest; do
  case "$key" in
    file) read -r a b <<<"$rest"; file[$a]="$b" ;;
    identity) read -r a b <<<"$rest"; identities+=("$a:$b") ;;
    pki_dir) pki_dir="$rest" ;;
  esac
done <<<"$plan"

umask 077
mkdir -p "$out"
chmod 700 "$out"
out="$(cd "$out" && pwd -P)"
[[ -n "$ca_dir" ]] || ca_dir="$(dirname "$out")/$(basename "$out")_ca"

# The CA folder holds what lets anyone sign a governance or mint an identity: it must not be
# where the stations read (docs/security.md, "CA keys stay offline").
inside() {  # inside CHILD PARENT: CHILD is PARENT or below it (both absolute, normalised)
  [[ "$1" == "$2" || "$1" == "$2"/* ]]
}
ca_dir="$(realpath -m "$ca_dir")"
if inside "$ca_dir" "$out" || inside "$out" "$ca_dir"; then
  echo "make_pki: the CA folder '$ca_dir' and the station folder '$out' must be apart (neither inside the" \
       "other): the stations read the station folder, and the CA keys must not be there" >&2
  exit 2
fi
if [[ -n "$pki_dir" && -d "$pki_dir" ]] && inside "$ca_dir" "$(cd "$pki_dir" && pwd -P)"; then
  echo "make_pki: the CA folder '$ca_dir' is inside the deployment's pki_dir '$pki_dir', which the stations" \
       "read: choose another --ca-dir" >&2
  exit 2
fi
mkdir -p "$ca_dir"
chmod 700 "$ca_dir"

# Several processes (demo, test set-up) may make the same PKI at once: one at a time.
exec 9>"$out/.lock"
flock 9

path_of() { local p="${file[$1]}"; echo "$out/${p//\{name\}/${2:-}}"; }

identity_ca="$(path_of identity_ca)"
permissions_ca="$(path_of permissions_ca)"
crl="$(path_of identity_crl)"
ca_identity="$ca_dir/identity_ca.pem"
ca_permissions="$ca_dir/permissions_ca.pem"
mkdir -p "$(dirname "$identity_ca")" "$(dirname "$permissions_ca")" "$(dirname "$crl")"

# A PKI made by an earlier make_pki.sh has its CA keys in the station folder: move them out.
for pair in "$identity_ca:$ca_identity" "$permissions_ca:$ca_permissions"; do
  station_cert="${pair%%:*}" ca_cert="${pair#*:}"
  old_key="${station_cert%.pem}.key"
  [[ -f "$old_key" ]] || continue
  if [[ ! -f "${ca_cert%.pem}.key" ]]; then
    mv "$old_key" "${ca_cert%.pem}.key"
    [[ -f "$station_cert" ]] && cp "$station_cert" "$ca_cert"
    echo "make_pki: moved the CA key $old_key out of the station folder to ${ca_cert%.pem}.key"
  elif cmp -s "$old_key" "${ca_cert%.pem}.key"; then
    rm -f "$old_key"
    echo "make_pki: removed the copy of a CA key from the station folder ($old_key)"
  else
    echo "make_pki: '$old_key' is a CA key in the station folder, and the CA folder '$ca_dir' holds another:" \
         "move one of them away by hand" >&2
    exit 1
  fi
done

# A CA: EC P-256 key and a self-signed certificate. digitalSignature is needed on the
# permissions CA: OpenSSL 3 refuses S/MIME signatures by a CA whose keyUsage lacks it.
make_ca() {  # cert_path common_name
  local cert="$1" key="${1%.pem}.key" cn="$2"
  openssl ecparam -name prime256v1 -genkey -noout -out "$key"
  chmod 600 "$key"
  openssl req -new -x509 -sha256 -key "$key" -out "$cert" -days "$ca_days" -subj "/O=teleop/CN=$cn" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
  chmod 644 "$cert"
  echo "make_pki: new CA $cert"
}

# The revocation database of the identity CA (openssl ca's index), in the CA folder.
crl_db="$ca_dir/identity_crl"
crl_conf="$crl_db/openssl.cnf"
reset_crl_db() {
  mkdir -p "$crl_db"
  : >"$crl_db/index.txt"
  echo 1000 >"$crl_db/crlnumber"
}
if [[ $rotate_ca -eq 1 || ! -f "$ca_identity" || ! -f "${ca_identity%.pem}.key" ]]; then
  make_ca "$ca_identity" "teleop identity CA"
  reset_crl_db  # the old CA's revocations mean nothing to the new one
fi
if [[ $rotate_ca -eq 1 || ! -f "$ca_permissions" || ! -f "${ca_permissions%.pem}.key" ]]; then
  make_ca "$ca_permissions" "teleop permissions CA"
fi
[[ -f "$crl_db/index.txt" ]] || reset_crl_db
cat >"$crl_conf" <<EOF
[ ca ]
default_ca = identity_ca
[ identity_ca ]
database = $crl_db/index.txt
crlnumber = $crl_db/crlnumber
certificate = $ca_identity
private_key = ${ca_identity%.pem}.key
default_md = sha256
default_crl_days = $crl_days
EOF
install -m 644 "$ca_identity" "$identity_ca"
install -m 644 "$ca_permissions" "$permissions_ca"

# revoke_cert CERT REASON: into the CRL database if the identity CA issued it and it is not there.
revoke_cert() {
  local cert="$1" reason="$2" serial
  [[ -f "$cert" ]] || return 0
  openssl verify -CAfile "$ca_identity" "$cert" >/dev/null 2>&1 || return 0
  serial="$(openssl x509 -in "$cert" -noout -serial | cut -d= -f2)"
  if ! awk -F'\t' -v s="$serial" '$1 == "R" && toupper($4) == toupper(s) { found = 1 } END { exit !found }' \
       "$crl_db/index.txt"; then
    openssl ca -config "$crl_conf" -revoke "$cert" -crl_reason "$reason" >/dev/null 2>&1
    echo "make_pki: revoked $cert (serial $serial, $reason)"
  fi
}

sign() {  # xml p7s: S/MIME, text mode, as Fast DDS verifies it (PKCS7_TEXT)
  openssl smime -sign -text -in "$1" -out "$2" -signer "$ca_permissions" -inkey "${ca_permissions%.pem}.key"
  chmod 644 "$2"
}

is_identity() {
  local entry
  for entry in "${identities[@]}"; do [[ "${entry%%:*}" == "$1" ]] && return 0; done
  return 1
}
declare -A new_key
for name in "${revoke[@]}"; do
  cert="$(path_of certificate "$name")"
  [[ -f "$cert" ]] || { echo "make_pki: --revoke $name: no certificate '$cert'" >&2; exit 2; }
  revoke_cert "$cert" keyCompromise
  if is_identity "$name"; then
    new_key[$name]=1
  else
    rm -f "$cert" "$(path_of private_key "$name")" "$(path_of permissions "$name")" \
      "$(path_of permissions "$name" | sed 's/\.p7s$/.xml/')"
    echo "make_pki: '$name' is no identity of $deployment: its files are removed"
  fi
done

governance="$(path_of governance)"
mkdir -p "$(dirname "$governance")"
"${docs[@]}" governance "$deployment" "${governance%.p7s}.xml"
sign "${governance%.p7s}.xml" "$governance"

iso_date() { date -u -d "$1" +%Y-%m-%dT%H:%M:%S; }

for entry in "${identities[@]}"; do
  name="${entry%%:*}"
  cert="$(path_of certificate "$name")"
  key="$(path_of private_key "$name")"
  perms="$(path_of permissions "$name")"
  mkdir -p "$(dirname "$cert")" "$(dirname "$key")" "$(dirname "$perms")"
  reissue=$rotate
  if [[ $rotate -eq 1 || -n "${new_key[$name]:-}" || ! -f "$key" ]]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$key"
    reissue=1
  fi
  chmod 600 "$key"
  if [[ $reissue -eq 0 ]]; then
    if [[ ! -f "$cert" ]] || ! openssl x509 -in "$cert" -noout -checkend 604800 >/dev/null 2>&1 ||
       ! openssl verify -CAfile "$ca_identity" "$cert" >/dev/null 2>&1 ||
       [[ "$(openssl x509 -in "$cert" -noout -pubkey)" != "$(openssl pkey -in "$key" -pubout)" ]]; then
      reissue=1
    fi
  fi
  if [[ $reissue -eq 1 ]]; then
    revoke_cert "$cert" superseded  # the replaced certificate must not stay usable
    csr="$(mktemp)"
    ext="$(mktemp)"
    printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$ext"
    openssl req -new -sha256 -key "$key" -subj "/O=teleop/CN=$name" -out "$csr"
    openssl x509 -req -sha256 -in "$csr" -CA "$ca_identity" -CAkey "${ca_identity%.pem}.key" \
      -set_serial "0x$(openssl rand -hex 16)" -days "$days" -extfile "$ext" -out "$cert" 2>/dev/null
    rm -f "$csr" "$ext"
    chmod 644 "$cert"
    echo "make_pki: new certificate for '$name' ($cert)"
  fi
  # The permissions' subject must be the certificate's subject in RFC 2253 order (CN=...,O=...).
  subject="$(openssl x509 -in "$cert" -noout -subject -nameopt RFC2253)"
  subject="${subject#subject=}"
  not_before="$(iso_date "$(openssl x509 -in "$cert" -noout -startdate | cut -d= -f2)")"
  not_after="$(iso_date "$(openssl x509 -in "$cert" -noout -enddate | cut -d= -f2)")"
  "${docs[@]}" permissions "$deployment" "$name" "$subject" "$not_before" "$not_after" "${perms%.p7s}.xml"
  sign "${perms%.p7s}.xml" "$perms"
done

# The CRL, always (possibly empty): every station of a secured deployment needs one.
openssl ca -config "$crl_conf" -gencrl -out "$crl" >/dev/null 2>&1
chmod 644 "$crl"
revoked="$(awk -F'\t' '$1 == "R"' "$crl_db/index.txt" | wc -l)"
echo "make_pki: PKI of $deployment in $out (${#identities[@]} identities, $revoked revoked in $crl);" \
     "CA keys in $ca_dir (keep them offline; copy only $out's files to the stations)"
