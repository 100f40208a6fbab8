#pragma once
// The OpenSSL pieces of the security material: owning handles, EC keys, X.509 certificates and
// S/MIME signed documents. Internal to taut::security (security.cpp is its only user); every
// failure is a SecurityError that names the file, or the operation, and OpenSSL's own reason.

#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <cstdint>
#include <ctime>
#include <memory>
#include <string>

namespace taut::security::detail {

struct OpensslFree {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(X509* p) const { X509_free(p); }
};
using KeyPtr = std::unique_ptr<EVP_PKEY, OpensslFree>;
using CertPtr = std::unique_ptr<X509, OpensslFree>;

// The whole file, or SecurityError "PATH: cannot be read: REASON".
std::string read_file(const std::string& path);

// OpenSSL's error queue as one line ("" when empty); the queue is cleared.
std::string openssl_errors();

// A new ECDSA key on prime256v1 (the curve of the DDS Security PKI-DH plugin's ECDSA-SHA256).
KeyPtr generate_key();

struct CertRequest {
  std::string common_name;  // CN
  bool is_ca = false;       // CA:TRUE, keyCertSign + cRLSign (+ digitalSignature, see .cpp)
  std::time_t not_before = 0;
  std::time_t not_after = 0;
};
// A certificate for `key`'s public half: self-signed when issuer is null, else signed by
// issuer / issuer_key. SHA-256, X.509 v3, a random 159-bit serial.
CertPtr make_certificate(const CertRequest& request, EVP_PKEY* key, X509* issuer,
                         EVP_PKEY* issuer_key);

// The subject as RFC 2253 text, exactly as Fast DDS's PKI-DH plugin prints it for matching
// the permissions' <subject_name> (X509_NAME_print_ex, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB).
std::string subject_rfc2253(X509* cert);
std::string serial_hex(X509* cert);
std::time_t not_before(X509* cert);
std::time_t not_after(X509* cert);

std::string cert_pem(X509* cert);
std::string key_pem(EVP_PKEY* key);  // PKCS#8, unencrypted

// Read a PEM file; SecurityError "PATH: ..." when it is missing or not what was expected.
CertPtr load_certificate(const std::string& path);
KeyPtr load_key(const std::string& path);

// `openssl smime -sign -text`: S/MIME, detached clear-signed, with the text/plain header that
// Fast DDS's Access-Permissions plugin strips when it verifies with PKCS7_TEXT.
std::string smime_sign(const std::string& content, X509* signer, EVP_PKEY* signer_key);

// Verifies an S/MIME document against `ca` (the signer must be `ca` itself, its chain valid
// now) and returns the signed content without the text header. Throws SecurityError naming
// `path` ("not an S/MIME signed document", "signature does not verify against CA_PATH ...").
std::string smime_verify(const std::string& document, const std::string& path, X509* ca,
                         const std::string& ca_path);

}  // namespace taut::security::detail
