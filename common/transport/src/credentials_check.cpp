#include "teleop/transport/credentials_check.hpp"

#include <fnmatch.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>
#include <string>
#include <vector>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <tinyxml2.h>

#include "teleop/transport/participant_defaults.hpp"
#include "teleop/transport/transport_error.hpp"
#include "teleop/transport/utc_time_zone.hpp"

namespace teleop::transport {
namespace {

struct Free {
  void operator()(BIO* p) const { BIO_free(p); }
  void operator()(X509* p) const { X509_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
  void operator()(STACK_OF(X509) * p) const { sk_X509_free(p); }
  void operator()(X509_CRL* p) const { X509_CRL_free(p); }
};
template <class T>
using Owned = std::unique_ptr<T, Free>;

[[noreturn]] void fail(const std::string& what, const std::string& path, const std::string& problem) {
  throw TransportError("DDS Security " + what + " '" + path + "': " + problem);
}

// The last OpenSSL error, for messages; clears the queue.
std::string opensslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no detail from OpenSSL";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

void requireReadable(const std::string& what, const std::string& path) {
  if (path.empty()) throw TransportError("DDS Security " + what + ": no file given");
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail(what, path, "does not exist");
  if (!S_ISREG(info.st_mode)) fail(what, path, "is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) fail(what, path, "is not readable by this process");
}

std::string modeText(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

Owned<BIO> openFile(const std::string& what, const std::string& path) {
  Owned<BIO> bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) fail(what, path, "cannot be opened: " + opensslError());
  return bio;
}

Owned<X509> loadCertificate(const std::string& what, const std::string& path) {
  Owned<BIO> bio = openFile(what, path);
  Owned<X509> cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(what, path, "is not a PEM X.509 certificate (" + opensslError() + ")");
  return cert;
}

std::string timeText(const ASN1_TIME* time) {
  Owned<BIO> bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), time);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

void requireInValidity(const std::string& what, const std::string& path, const X509* cert) {
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) > 0) {
    fail(what, path, "is not valid yet (not before " + timeText(X509_get0_notBefore(cert)) + ")");
  }
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) < 0) {
    fail(what, path, "expired on " + timeText(X509_get0_notAfter(cert)) +
                         " (make a new one: deploy/security/make_pki.sh, docs/security.md)");
  }
}

std::string subjectRfc2253(const X509* cert) {
  Owned<BIO> bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

// RFC 2253 names compared as Fast DDS does, ignoring blanks around ',' '+' and '='.
std::string normalizedName(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      const char before = out.empty() ? ',' : out.back();
      size_t j = i;
      while (j < name.size() && std::isspace(static_cast<unsigned char>(name[j]))) ++j;
      const char after = j < name.size() ? name[j] : ',';
      if (before == ',' || before == '=' || before == '+' || after == ',' || after == '=' || after == '+') continue;
    }
    out += c;
  }
  return out;
}

// The signed content of an S/MIME document, verified against `ca` alone, with the flags Fast DDS
// uses (text mode, signer must be the CA itself, no chain check of the signer).
std::string verifiedContent(const std::string& what, const std::string& path, X509* ca, const std::string& ca_path) {
  Owned<BIO> in = openFile(what, path);
  BIO* detached = nullptr;
  Owned<PKCS7> p7(SMIME_read_PKCS7(in.get(), &detached));
  Owned<BIO> content(detached);
  if (!p7) fail(what, path, "is not an S/MIME signed document (" + opensslError() + ")");
  Owned<STACK_OF(X509)> signers(sk_X509_new_null());
  sk_X509_push(signers.get(), ca);
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), signers.get(), nullptr, content.get(), out.get(),
                   PKCS7_TEXT | PKCS7_NOVERIFY | PKCS7_NOINTERN) != 1) {
    fail(what, path, "signature does not verify with the permissions CA '" + ca_path +
                         "': the file was changed after signing, or another CA signed it (" + opensslError() + ")");
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

std::string childText(const tinyxml2::XMLElement* parent, const char* name) {
  const tinyxml2::XMLElement* child = parent ? parent->FirstChildElement(name) : nullptr;
  return child && child->GetText() ? child->GetText() : "";
}

// <domains> with <id>N</id> and <id_range><min>A</min><max>B</max></id_range> entries.
bool domainsCover(const tinyxml2::XMLElement* domains, std::uint32_t domain_id) {
  if (!domains) return false;
  for (const auto* e = domains->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "id" && e->GetText() && std::to_string(domain_id) == e->GetText()) return true;
    if (name == "id_range") {
      const std::string min = childText(e, "min"), max = childText(e, "max");
      try {
        const long lo = min.empty() ? 0 : std::stol(min);
        const long hi = max.empty() ? kMaxDomainId : std::stol(max);
        if (lo <= static_cast<long>(domain_id) && static_cast<long>(domain_id) <= hi) return true;
      } catch (const std::exception&) {
        continue;
      }
    }
  }
  return false;
}

const tinyxml2::XMLElement* parseDds(tinyxml2::XMLDocument& doc, const std::string& what, const std::string& path,
                                      const std::string& content) {
  if (doc.Parse(content.c_str(), content.size()) != tinyxml2::XML_SUCCESS || !doc.FirstChildElement("dds")) {
    fail(what, path, "the signed content is not a <dds> XML document");
  }
  return doc.FirstChildElement("dds");
}

void checkPermissions(const std::string& path, const std::string& content, const std::string& subject,
                      const std::string& cert_path, std::uint32_t domain_id) {
  tinyxml2::XMLDocument doc;
  const auto* dds = parseDds(doc, "permissions", path, content);
  const auto* permissions = dds->FirstChildElement("permissions");
  std::string subjects;
  for (const auto* grant = permissions ? permissions->FirstChildElement("grant") : nullptr; grant;
       grant = grant->NextSiblingElement("grant")) {
    const std::string granted = childText(grant, "subject_name");
    if (normalizedName(granted) != normalizedName(subject)) {
      subjects += (subjects.empty() ? "'" : ", '") + granted + "'";
      continue;
    }
    const auto* validity = grant->FirstChildElement("validity");
    const std::time_t now = std::time(nullptr);
    const std::time_t not_before = permissionsTime(childText(validity, "not_before"));
    const std::time_t not_after = permissionsTime(childText(validity, "not_after"));
    if (not_before < 0 || not_after < 0) fail("permissions", path, "grant for '" + subject + "' has no valid <validity>");
    if (now < not_before) fail("permissions", path, "grant for '" + subject + "' is not valid before " + childText(validity, "not_before") + " UTC");
    if (now > not_after) fail("permissions", path, "grant for '" + subject + "' expired on " + childText(validity, "not_after") + " UTC");
    for (const auto* rule = grant->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
      if (domainsCover(rule->FirstChildElement("domains"), domain_id)) return;
    }
    fail("permissions", path, "grant for '" + subject + "' allows nothing in domain " + std::to_string(domain_id) +
                                  " (remake the PKI for it: transport.domain_id, or a transport.security.domains range with "
                                  "purpose: development)");
  }
  fail("permissions", path, "is for another subject: it grants " + (subjects.empty() ? std::string("no subject") : subjects) +
                                ", not '" + subject + "' of certificate '" + cert_path + "'");
}

// --- the identity CRL -------------------------------------------------------------------------

Owned<X509_CRL> loadCrl(const std::string& path) {
  Owned<BIO> bio = openFile("identity CRL", path);
  Owned<X509_CRL> crl(PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr));
  if (!crl) fail("identity CRL", path, "is not a PEM X.509 CRL (" + opensslError() + ")");
  return crl;
}

std::string serialText(const ASN1_INTEGER* serial) {
  Owned<BIO> bio(BIO_new(BIO_s_mem()));
  i2a_ASN1_INTEGER(bio.get(), serial);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

// As Fast DDS will use it: issued and signed by the identity CA, inside its update dates (an
// expired CRL makes every certificate verification fail, X509_V_ERR_CRL_HAS_EXPIRED), and not
// listing this station's certificate.
void checkCrl(const SecurityConfig& s, X509* identity_ca, X509* cert) {
  const Owned<X509_CRL> crl = loadCrl(s.identity_crl);
  if (X509_NAME_cmp(X509_CRL_get_issuer(crl.get()), X509_get_subject_name(identity_ca)) != 0) {
    fail("identity CRL", s.identity_crl, "was not issued by the identity CA '" + s.identity_ca +
                                             "' (another issuer): Fast DDS would then refuse every certificate");
  }
  if (X509_CRL_verify(crl.get(), X509_get0_pubkey(identity_ca)) != 1) {
    ERR_clear_error();
    fail("identity CRL", s.identity_crl, "signature does not verify with the identity CA '" + s.identity_ca +
                                             "': the file was changed, or another CA signed it");
  }
  if (X509_cmp_current_time(X509_CRL_get0_lastUpdate(crl.get())) > 0) {
    fail("identity CRL", s.identity_crl,
         "is not valid yet (last update " + timeText(X509_CRL_get0_lastUpdate(crl.get())) + ")");
  }
  const ASN1_TIME* next = X509_CRL_get0_nextUpdate(crl.get());
  if (next == nullptr) fail("identity CRL", s.identity_crl, "has no next update date (expected one)");
  if (X509_cmp_current_time(next) < 0) {
    fail("identity CRL", s.identity_crl,
         "expired on " + timeText(next) +
             ": Fast DDS refuses every certificate with an expired CRL (remake it: deploy/security/make_pki.sh, "
             "and copy it to every station)");
  }
  X509_REVOKED* revoked = nullptr;
  if (X509_CRL_get0_by_cert(crl.get(), &revoked, cert) == 1) {
    fail("certificate", s.certificate,
         "is revoked by the identity CRL '" + s.identity_crl + "' (serial " +
             serialText(X509_REVOKED_get0_serialNumber(revoked)) + ", since " +
             timeText(X509_REVOKED_get0_revocationDate(revoked)) +
             "): this station needs a new certificate (make_pki.sh)");
  }
}

// --- CA private keys that must not be in the station's folder ----------------------------------

int noPassword(char*, int, int, void*) { return 0; }  // encrypted keys are skipped, never prompted for

// Folders a station reads its files from: the PKI folder (with its sub-folders) and each file's own.
std::set<std::string> stationFolders(const SecurityConfig& s) {
  namespace fs = std::filesystem;
  std::set<std::string> folders;
  std::error_code error;
  if (!s.pki_dir.empty() && fs::is_directory(s.pki_dir, error)) {
    folders.insert(fs::weakly_canonical(s.pki_dir, error).string());
    int visited = 0;
    for (fs::recursive_directory_iterator it(s.pki_dir, fs::directory_options::skip_permission_denied, error), end;
         !error && it != end && visited < 4096; it.increment(error), ++visited) {
      if (it.depth() < 4 && it->is_directory(error)) folders.insert(fs::weakly_canonical(it->path(), error).string());
    }
  }
  for (const std::string* file : {&s.identity_ca, &s.permissions_ca, &s.governance, &s.certificate, &s.private_key,
                                  &s.permissions, &s.identity_crl}) {
    if (!file->empty()) folders.insert(fs::weakly_canonical(fs::path(*file).parent_path(), error).string());
  }
  return folders;
}

// A readable file in the station's folders that is the private key of either CA stops the
// station: whoever reads this folder could sign a governance or mint identities.
void refuseCaKeys(const SecurityConfig& s, X509* identity_ca, X509* permissions_ca) {
  namespace fs = std::filesystem;
  std::error_code error;
  for (const std::string& folder : stationFolders(s)) {
    int files = 0;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, error), end;
         !error && it != end && files < 1024; it.increment(error), ++files) {
      std::error_code e;
      if (!it->is_regular_file(e) || it->file_size(e) > 65536 || ::access(it->path().c_str(), R_OK) != 0) continue;
      Owned<BIO> bio(BIO_new_file(it->path().c_str(), "r"));
      if (!bio) continue;
      Owned<EVP_PKEY> key(PEM_read_bio_PrivateKey(bio.get(), nullptr, noPassword, nullptr));
      ERR_clear_error();
      if (!key) continue;
      for (const auto& [ca, ca_path, what] :
           {std::tuple<X509*, const std::string&, const char*>{identity_ca, s.identity_ca, "identity CA"},
            std::tuple<X509*, const std::string&, const char*>{permissions_ca, s.permissions_ca, "permissions CA"}}) {
        if (EVP_PKEY_eq(key.get(), X509_get0_pubkey(ca)) == 1) {
          fail("PKI folder", folder,
               "holds the private key of the " + std::string(what) + " '" + ca_path + "' (" + it->path().string() +
                   "), readable by this station: CA keys stay off the stations (make_pki.sh keeps them in its CA "
                   "folder, e.g. <pki>_ca); remove it from here");
        }
      }
      ERR_clear_error();
    }
  }
}

}  // namespace

std::time_t permissionsTime(const std::string& text) {
  useUtcTimeZone();
  // As Fast DDS 2.9.1's PermissionsParser.cpp: std::get_time "%Y-%m-%dT%T" into a zeroed tm, then
  // std::mktime (local time, which useUtcTimeZone made UTC).
  std::tm tm{};
  std::istringstream stream(text);
  stream >> std::get_time(&tm, "%Y-%m-%dT%T");
  if (stream.fail()) return -1;
  return std::mktime(&tm);
}

namespace {

// Strength of a governance protection kind: NONE < SIGN(_WITH_ORIGIN_AUTHENTICATION) <
// ENCRYPT(_WITH_ORIGIN_AUTHENTICATION); -1 for a word Fast DDS does not know.
int protectionLevel(const std::string& kind) {
  if (kind == "NONE") return 0;
  if (kind == "SIGN" || kind == "SIGN_WITH_ORIGIN_AUTHENTICATION") return 1;
  if (kind == "ENCRYPT" || kind == "ENCRYPT_WITH_ORIGIN_AUTHENTICATION") return 2;
  return -1;
}

// What a deployment's `protection` requires of its governance (pki_documents.py writes exactly
// this): discovery and liveliness of the participant, and metadata and data of every topic.
// RTPS-message protection is NONE in both (every submessage is protected already), and sign
// protects the payload through the submessage MAC (data NONE, docs/security.md).
struct RequiredProtection {
  const char* rtps;
  const char* discovery;
  const char* liveliness;
  const char* metadata;
  const char* data;
};

RequiredProtection requiredFor(const std::string& protection) {
  if (protection == "sign") return {"NONE", "SIGN", "SIGN", "SIGN", "NONE"};
  if (protection == "encrypt") return {"NONE", "ENCRYPT", "ENCRYPT", "ENCRYPT", "ENCRYPT"};
  throw TransportError("DDS Security: protection '" + protection + "' is unknown (expected encrypt or sign)");
}

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const size_t last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// A boolean element as tinyxml2's QueryBoolText reads it (Fast DDS's GovernanceParser).
bool boolElement(const std::string& path, const std::string& where, const tinyxml2::XMLElement* parent,
                 const char* name) {
  const tinyxml2::XMLElement* e = parent->FirstChildElement(name);
  bool value = false;
  if (e == nullptr || e->QueryBoolText(&value) != tinyxml2::XML_SUCCESS) {
    fail("governance", path, where + ": no boolean <" + name + ">");
  }
  return value;
}

void requireBool(const std::string& path, const std::string& where, const tinyxml2::XMLElement* parent,
                 const char* name, bool expected, const std::string& why) {
  const bool value = boolElement(path, where, parent, name);
  if (value != expected) {
    fail("governance", path, where + ": " + name + " is " + (value ? "true" : "false") + ", expected " +
                                 (expected ? "true" : "false") + " (" + why + ")");
  }
}

void requireKind(const std::string& path, const std::string& where, const tinyxml2::XMLElement* parent,
                 const char* name, const char* at_least, const std::string& protection) {
  const std::string kind = trimmed(childText(parent, name));
  const int level = protectionLevel(kind);
  if (level < 0) fail("governance", path, where + ": <" + name + "> is '" + kind + "', not a protection kind");
  if (level < protectionLevel(at_least)) {
    fail("governance", path, where + ": " + name + " is " + kind + ", expected " + at_least +
                                 " or stronger (transport.security.protection: " + protection + ")");
  }
}

}  // namespace

void checkGovernanceRules(const std::string& path, const std::string& content, std::uint32_t domain_id,
                          const std::string& protection, const std::vector<std::string>& topic_names) {
  const RequiredProtection required = requiredFor(protection);
  tinyxml2::XMLDocument doc;
  const auto* dds = parseDds(doc, "governance", path, content);
  const auto* rules = dds->FirstChildElement("domain_access_rules");
  // Fast DDS applies the first domain_rule that covers the domain (Permissions.cpp).
  const tinyxml2::XMLElement* rule = rules ? rules->FirstChildElement("domain_rule") : nullptr;
  while (rule != nullptr && !domainsCover(rule->FirstChildElement("domains"), domain_id)) {
    rule = rule->NextSiblingElement("domain_rule");
  }
  if (rule == nullptr) fail("governance", path, "has no domain_rule for domain " + std::to_string(domain_id));
  const std::string where = "domain_rule for domain " + std::to_string(domain_id);
  requireBool(path, where, rule, "allow_unauthenticated_participants", false,
              "a participant without credentials must not join a secured deployment");
  requireBool(path, where, rule, "enable_join_access_control", true,
              "only participants with permissions for this domain may join");
  requireKind(path, where, rule, "rtps_protection_kind", required.rtps, protection);
  requireKind(path, where, rule, "discovery_protection_kind", required.discovery, protection);
  requireKind(path, where, rule, "liveliness_protection_kind", required.liveliness, protection);
  const auto* topic_rules = rule->FirstChildElement("topic_access_rules");
  for (const std::string& topic : topic_names) {
    // The first topic_rule whose expression matches the name, as Fast DDS's StringMatching (fnmatch
    // either way round).
    const tinyxml2::XMLElement* topic_rule = topic_rules ? topic_rules->FirstChildElement("topic_rule") : nullptr;
    for (; topic_rule != nullptr; topic_rule = topic_rule->NextSiblingElement("topic_rule")) {
      const std::string expression = trimmed(childText(topic_rule, "topic_expression"));
      if (::fnmatch(expression.c_str(), topic.c_str(), FNM_NOESCAPE) == 0 ||
          ::fnmatch(topic.c_str(), expression.c_str(), FNM_NOESCAPE) == 0) {
        break;
      }
    }
    if (topic_rule == nullptr) fail("governance", path, where + ": no topic_rule for topic '" + topic + "'");
    const std::string at = where + ", topic_rule '" + trimmed(childText(topic_rule, "topic_expression")) +
                           "' (topic '" + topic + "')";
    requireBool(path, at, topic_rule, "enable_discovery_protection", true, "the topic's discovery is protected");
    requireBool(path, at, topic_rule, "enable_liveliness_protection", true, "the topic's liveliness is protected");
    requireBool(path, at, topic_rule, "enable_read_access_control", true, "only permitted readers may read");
    requireBool(path, at, topic_rule, "enable_write_access_control", true, "only permitted writers may write");
    requireKind(path, at, topic_rule, "metadata_protection_kind", required.metadata, protection);
    requireKind(path, at, topic_rule, "data_protection_kind", required.data, protection);
  }
}

void checkCredentials(const SecurityConfig& s, std::uint32_t domain_id, const std::vector<std::string>& topic_names) {
  useUtcTimeZone();  // the permissions' validity is read as Fast DDS will (utc_time_zone.hpp)
  if (s.identity.empty()) {
    throw TransportError("DDS Security: this process has no station name, so no credentials to join the secured "
                         "domain with");
  }
  requireReadable("identity CA", s.identity_ca);
  requireReadable("permissions CA", s.permissions_ca);
  requireReadable("governance", s.governance);
  requireReadable("certificate", s.certificate);
  requireReadable("private key", s.private_key);
  requireReadable("permissions", s.permissions);
  if (s.identity_crl.empty()) throw TransportError("DDS Security identity CRL: no file given");
  requireReadable("identity CRL", s.identity_crl);

  struct stat key_info {};
  ::stat(s.private_key.c_str(), &key_info);
  if ((key_info.st_mode & 077) != 0) {
    fail("private key", s.private_key, "is accessible by group or others (mode " + modeText(key_info.st_mode) +
                                           "): chmod 600 it");
  }

  const Owned<X509> identity_ca = loadCertificate("identity CA", s.identity_ca);
  requireInValidity("identity CA", s.identity_ca, identity_ca.get());
  const Owned<X509> permissions_ca = loadCertificate("permissions CA", s.permissions_ca);
  requireInValidity("permissions CA", s.permissions_ca, permissions_ca.get());
  if (!s.allow_shared_ca && EVP_PKEY_eq(X509_get0_pubkey(identity_ca.get()), X509_get0_pubkey(permissions_ca.get())) == 1) {
    fail("permissions CA", s.permissions_ca,
         "is the identity CA '" + s.identity_ca + "' (the same key), expected a separate CA: with one CA for both, "
         "Fast DDS 2.9.1 lets a participant sign its own permissions (make_pki.sh makes two; "
         "transport.security.allow_shared_ca: true accepts one)");
  }
  ERR_clear_error();
  refuseCaKeys(s, identity_ca.get(), permissions_ca.get());
  const Owned<X509> cert = loadCertificate("certificate", s.certificate);
  requireInValidity("certificate", s.certificate, cert.get());

  Owned<X509_STORE> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), identity_ca.get());
  Owned<X509_STORE_CTX> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    fail("certificate", s.certificate, std::string("was not issued by the identity CA '") + s.identity_ca +
                                           "' (" + X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")");
  }
  checkCrl(s, identity_ca.get(), cert.get());

  {
    Owned<BIO> bio = openFile("private key", s.private_key);
    Owned<EVP_PKEY> key(PEM_read_bio_PrivateKey(bio.get(), nullptr, noPassword, nullptr));
    if (!key) fail("private key", s.private_key, "is not an unencrypted PEM private key (" + opensslError() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      fail("private key", s.private_key, "does not match certificate '" + s.certificate + "'");
    }
  }

  checkGovernanceRules(s.governance,
                       verifiedContent("governance", s.governance, permissions_ca.get(), s.permissions_ca), domain_id,
                       s.protection, topic_names);
  checkPermissions(s.permissions, verifiedContent("permissions", s.permissions, permissions_ca.get(), s.permissions_ca),
                   subjectRfc2253(cert.get()), s.certificate, domain_id);
}

}  // namespace teleop::transport
