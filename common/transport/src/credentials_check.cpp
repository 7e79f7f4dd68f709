#include "teleop/transport/credentials_check.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <tinyxml2.h>

#include "teleop/transport/transport_error.hpp"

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
        const long hi = max.empty() ? 232 : std::stol(max);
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

void checkGovernance(const std::string& path, const std::string& content, std::uint32_t domain_id) {
  tinyxml2::XMLDocument doc;
  const auto* dds = parseDds(doc, "governance", path, content);
  const auto* rules = dds->FirstChildElement("domain_access_rules");
  for (const auto* rule = rules ? rules->FirstChildElement("domain_rule") : nullptr; rule;
       rule = rule->NextSiblingElement("domain_rule")) {
    if (domainsCover(rule->FirstChildElement("domains"), domain_id)) return;
  }
  fail("governance", path, "has no domain_rule for domain " + std::to_string(domain_id));
}

std::time_t parseUtc(const std::string& text) {
  std::tm tm{};
  if (!strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm)) return -1;
  return timegm(&tm);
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
    const std::time_t not_before = parseUtc(childText(validity, "not_before"));
    const std::time_t not_after = parseUtc(childText(validity, "not_after"));
    if (not_before < 0 || not_after < 0) fail("permissions", path, "grant for '" + subject + "' has no valid <validity>");
    if (now < not_before) fail("permissions", path, "grant for '" + subject + "' is not valid before " + childText(validity, "not_before"));
    if (now > not_after) fail("permissions", path, "grant for '" + subject + "' expired on " + childText(validity, "not_after"));
    for (const auto* rule = grant->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
      if (domainsCover(rule->FirstChildElement("domains"), domain_id)) return;
    }
    fail("permissions", path, "grant for '" + subject + "' allows nothing in domain " + std::to_string(domain_id) +
                                  " (remake the PKI with this domain in transport.security.domains)");
  }
  fail("permissions", path, "is for another subject: it grants " + (subjects.empty() ? std::string("no subject") : subjects) +
                                ", not '" + subject + "' of certificate '" + cert_path + "'");
}

}  // namespace

void checkCredentials(const SecurityConfig& s, std::uint32_t domain_id) {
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

  {
    Owned<BIO> bio = openFile("private key", s.private_key);
    Owned<EVP_PKEY> key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) fail("private key", s.private_key, "is not an unencrypted PEM private key (" + opensslError() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      fail("private key", s.private_key, "does not match certificate '" + s.certificate + "'");
    }
  }

  checkGovernance(s.governance, verifiedContent("governance", s.governance, permissions_ca.get(), s.permissions_ca),
                  domain_id);
  checkPermissions(s.permissions, verifiedContent("permissions", s.permissions, permissions_ca.get(), s.permissions_ca),
                   subjectRfc2253(cert.get()), s.certificate, domain_id);
}

}  // namespace teleop::transport
