#!/usr/bin/env bash
# Makes the DDS Security PKI of one deployment (docs/security.md):
#   an identity CA and a separate permissions CA (Fast DDS 2.9.1 lets a participant sign its own
#   permissions when one CA does both), a private key and certificate per station identity, and
#   the governance and per-identity permissions documents, signed by the permissions CA (S/MIME).
# What to make is read from the deployment's transport.security section: protection (encrypt or
# sign), domains, topic_prefix, identities (station name: role) and the file names.
# Rerunning keeps existing keys; certificates are re-issued only when missing, issued by another
# CA, or within 7 days of expiry; governance and permissions are always rewritten and re-signed.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: deploy/security/make_pki.sh OUT_DIR --deployment FILE [--rotate] [--rotate-ca] [--days N]

  OUT_DIR            where the PKI goes (made mode 0700; keys are mode 0600). Never commit it.
  --deployment FILE  deployment file whose transport.security section says what to make
  --rotate           new private keys and certificates for every identity (CAs kept)
  --rotate-ca        new CAs as well (every identity is re-issued; old certificates stop working)
  --days N           validity of identity certificates and permissions, days (default 365)
  --ca-days N        validity of new CA certificates, days (default 3650)
  -h, --help         this text
USAGE
}

out="" deployment="" rotate=0 rotate_ca=0 days=365 ca_days=3650
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --deployment) deployment="${2:?--deployment needs a file}"; shift 2 ;;
    --rotate) rotate=1; shift ;;
    --rotate-ca) rotate=1; rotate_ca=1; shift ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    --ca-days) ca_days="${2:?--ca-days needs a number}"; shift 2 ;;
    -*) echo "make_pki: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *) [[ -z "$out" ]] || { echo "make_pki: more than one OUT_DIR" >&2; exit 2; }; out="$1"; shift ;;
  esac
done
[[ -n "$out" && -n "$deployment" ]] || { usage >&2; exit 2; }
[[ -f "$deployment" ]] || { echo "make_pki: deployment file '$deployment' does not exist" >&2; exit 2; }
[[ "$days" =~ ^[0-9]+$ && "$days" -ge 1 ]] || { echo "make_pki: --days '$days' is not a positive number" >&2; exit 2; }
[[ "$ca_days" =~ ^[0-9]+$ && "$ca_days" -ge 1 ]] || { echo "make_pki: --ca-days '$ca_days' is not a positive number" >&2; exit 2; }
command -v openssl >/dev/null || { echo "make_pki: openssl is not installed (apt-get install openssl)" >&2; exit 1; }

here="$(cd "$(dirname "$0")" && pwd)"
docs=("/usr/bin/python3" "$here/pki_documents.py")
plan="$("${docs[@]}" plan "$deployment")"

umask 077
mkdir -p "$out"
chmod 700 "$out"
out="$(cd "$out" && pwd)"
# Several processes (demo, test set-up) may make the same PKI at once: one at a time.
exec 9>"$out/.lock"
flock 9

declare -A file
identities=()
while read -r key a b c; do
  case "$key" in
    file) file[$a]="$b" ;;
    identity) identities+=("$a:$b") ;;
  esac
done <<<"$plan"

path_of() { local p="${file[$1]}"; echo "$out/${p//\{name\}/${2:-}}"; }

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

identity_ca="$(path_of identity_ca)"
permissions_ca="$(path_of permissions_ca)"
mkdir -p "$(dirname "$identity_ca")" "$(dirname "$permissions_ca")"
if [[ $rotate_ca -eq 1 || ! -f "$identity_ca" || ! -f "${identity_ca%.pem}.key" ]]; then
  make_ca "$identity_ca" "teleop identity CA"
fi
if [[ $rotate_ca -eq 1 || ! -f "$permissions_ca" || ! -f "${permissions_ca%.pem}.key" ]]; then
  make_ca "$permissions_ca" "teleop permissions CA"
fi

sign() {  # xml p7s: S/MIME, text mode, as Fast DDS verifies it (PKCS7_TEXT)
  openssl smime -sign -text -in "$1" -out "$2" -signer "$permissions_ca" -inkey "${permissions_ca%.pem}.key"
  chmod 644 "$2"
}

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
  if [[ $rotate -eq 1 || ! -f "$key" ]]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$key"
    reissue=1
  fi
  chmod 600 "$key"
  if [[ $reissue -eq 0 ]]; then
    if [[ ! -f "$cert" ]] || ! openssl x509 -in "$cert" -noout -checkend 604800 >/dev/null 2>&1 ||
       ! openssl verify -CAfile "$identity_ca" "$cert" >/dev/null 2>&1 ||
       [[ "$(openssl x509 -in "$cert" -noout -pubkey)" != "$(openssl pkey -in "$key" -pubout)" ]]; then
      reissue=1
    fi
  fi
  if [[ $reissue -eq 1 ]]; then
    csr="$(mktemp)"
    ext="$(mktemp)"
    printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$ext"
    openssl req -new -sha256 -key "$key" -subj "/O=teleop/CN=$name" -out "$csr"
    openssl x509 -req -sha256 -in "$csr" -CA "$identity_ca" -CAkey "${identity_ca%.pem}.key" \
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
echo "make_pki: PKI of $deployment in $out (${#identities[@]} identities)"
