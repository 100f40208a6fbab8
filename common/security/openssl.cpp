#include "common/security/openssl.hpp"

#include <openssl/asn1.h>
#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/obj_mac.h>
#include <openssl/pem.h>
#include <openssl/x509v3.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/security/security.hpp"

namespace taut::security::detail {
namespace {

struct BioFree {
  void operator()(BIO* p) const { BIO_free(p); }
};
using BioPtr = std::unique_ptr<BIO, BioFree>;
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
};
struct StackFree {
  void operator()(STACK_OF(X509) * p) const { sk_X509_free(p); }
};
struct BnFree {
  void operator()(BIGNUM* p) const { BN_free(p); }
};
struct CtxFree {
  void operator()(EVP_PKEY_CTX* p) const { EVP_PKEY_CTX_free(p); }
};

[[noreturn]] void fail(const std::string& what) {
  const std::string why = openssl_errors();
  throw SecurityError(why.empty() ? what : what + " (" + why + ")");
}

BioPtr memory_bio() {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (!bio) fail("OpenSSL: cannot allocate a memory buffer");
  return bio;
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

BioPtr text_bio(const std::string& text) {
  BioPtr bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  if (!bio) fail("OpenSSL: cannot allocate a memory buffer");
  return bio;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (ext == nullptr) fail(std::string("OpenSSL: cannot make the extension ") + OBJ_nid2sn(nid));
  const int ok = X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
  if (ok != 1) fail(std::string("OpenSSL: cannot add the extension ") + OBJ_nid2sn(nid));
}

std::time_t to_time(const ASN1_TIME* t) {
  std::tm tm{};
  if (t == nullptr || ASN1_TIME_to_tm(t, &tm) != 1) return 0;
  return timegm(&tm);
}

}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SecurityError(path + ": cannot be read: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SecurityError(path + ": cannot be read: " + std::strerror(errno));
  return text.str();
}

std::string openssl_errors() {
  std::string text;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    if (!text.empty()) text += "; ";
    text += buf;
  }
  return text;
}

KeyPtr generate_key() {
  std::unique_ptr<EVP_PKEY_CTX, CtxFree> ctx(EVP_PKEY_CTX_new_id(EVP_PKEY_EC, nullptr));
  EVP_PKEY* key = nullptr;
  if (!ctx || EVP_PKEY_keygen_init(ctx.get()) != 1 ||
      EVP_PKEY_CTX_set_ec_paramgen_curve_nid(ctx.get(), NID_X9_62_prime256v1) != 1 ||
      EVP_PKEY_CTX_set_ec_param_enc(ctx.get(), OPENSSL_EC_NAMED_CURVE) != 1 ||
      EVP_PKEY_keygen(ctx.get(), &key) != 1) {
    fail("OpenSSL: cannot generate a prime256v1 key");
  }
  return KeyPtr(key);
}

CertPtr make_certificate(const CertRequest& request, EVP_PKEY* key, X509* issuer,
                         EVP_PKEY* issuer_key) {
  CertPtr cert(X509_new());
  if (!cert) fail("OpenSSL: cannot allocate a certificate");
  X509* c = cert.get();
  X509_set_version(c, 2);  // v3

  // A random positive serial of 159 bits (RFC 5280 4.1.2.2: at most 20 octets).
  std::unique_ptr<BIGNUM, BnFree> bn(BN_new());
  if (!bn || BN_rand(bn.get(), 159, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(bn.get(), X509_get_serialNumber(c)) == nullptr) {
    fail("OpenSSL: cannot make a serial number");
  }
  if (ASN1_TIME_set(X509_getm_notBefore(c), request.not_before) == nullptr ||
      ASN1_TIME_set(X509_getm_notAfter(c), request.not_after) == nullptr) {
    fail("OpenSSL: cannot set the validity");
  }

  // O first, CN last: the RFC 2253 text (most specific first) is then "CN=<name>,O=Taut".
  X509_NAME* name = X509_get_subject_name(c);
  const auto add = [&](const char* field, const std::string& value) {
    if (X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1,
                                   0) != 1) {
      fail(std::string("OpenSSL: cannot set the subject's ") + field);
    }
  };
  add("O", "Taut");
  add("CN", request.common_name);
  X509* signer = issuer != nullptr ? issuer : c;
  if (X509_set_issuer_name(c, X509_get_subject_name(signer)) != 1 || X509_set_pubkey(c, key) != 1) {
    fail("OpenSSL: cannot set the issuer or the public key");
  }

  if (request.is_ca) {
    add_extension(c, signer, NID_basic_constraints, "critical,CA:TRUE");
    // digitalSignature beside keyCertSign and cRLSign: the CA signs the governance and the
    // permissions as S/MIME, and OpenSSL's smime_sign purpose (PKCS7_verify with a store, as
    // Fast DDS 2.9 verifies them) rejects a signer whose keyUsage lacks it.
    add_extension(c, signer, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
    add_extension(c, signer, NID_subject_key_identifier, "hash");
  } else {
    add_extension(c, signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(c, signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
    add_extension(c, signer, NID_subject_key_identifier, "hash");
    add_extension(c, signer, NID_authority_key_identifier, "keyid:always");
  }
  if (X509_sign(c, issuer_key != nullptr ? issuer_key : key, EVP_sha256()) <= 0) {
    fail("OpenSSL: cannot sign the certificate of " + request.common_name);
  }
  return cert;
}

std::string subject_rfc2253(X509* cert) {
  BioPtr bio = memory_bio();
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(bio.get());
}

std::string serial_hex(X509* cert) {
  std::unique_ptr<BIGNUM, BnFree> bn(ASN1_INTEGER_to_BN(X509_get0_serialNumber(cert), nullptr));
  if (!bn) return "";
  char* hex = BN_bn2hex(bn.get());
  std::string text = hex != nullptr ? hex : "";
  OPENSSL_free(hex);
  return text;
}

std::time_t not_before(X509* cert) { return to_time(X509_get0_notBefore(cert)); }
std::time_t not_after(X509* cert) { return to_time(X509_get0_notAfter(cert)); }

std::string cert_pem(X509* cert) {
  BioPtr bio = memory_bio();
  if (PEM_write_bio_X509(bio.get(), cert) != 1) fail("OpenSSL: cannot write a certificate");
  return bio_text(bio.get());
}

std::string key_pem(EVP_PKEY* key) {
  BioPtr bio = memory_bio();
  if (PEM_write_bio_PKCS8PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    fail("OpenSSL: cannot write a private key");
  }
  return bio_text(bio.get());
}

CertPtr load_certificate(const std::string& path) {
  const std::string text = read_file(path);
  BioPtr bio = text_bio(text);
  CertPtr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) {
    openssl_errors();
    throw SecurityError(path + ": not a PEM certificate");
  }
  return cert;
}

KeyPtr load_key(const std::string& path) {
  const std::string text = read_file(path);
  BioPtr bio = text_bio(text);
  KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) {
    openssl_errors();
    throw SecurityError(path + ": not an unencrypted PEM private key");
  }
  return key;
}

std::string smime_sign(const std::string& content, X509* signer, EVP_PKEY* signer_key) {
  // The flags of `openssl smime -sign -text` (detached is its default; it streams the content
  // when it writes S/MIME).
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  BioPtr in = text_bio(content);
  std::unique_ptr<PKCS7, Pkcs7Free> p7(PKCS7_sign(signer, signer_key, nullptr, in.get(), flags));
  if (!p7) fail("OpenSSL: cannot sign");
  BioPtr out = memory_bio();
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) {
    fail("OpenSSL: cannot write the S/MIME document");
  }
  return bio_text(out.get());
}

std::string smime_verify(const std::string& document, const std::string& path, X509* ca,
                         const std::string& ca_path) {
  BioPtr in = text_bio(document);
  BIO* content_raw = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(in.get(), &content_raw));
  BioPtr content(content_raw);
  if (!p7) {
    openssl_errors();
    throw SecurityError(path + ": not an S/MIME signed document");
  }
  if (!content) {
    throw SecurityError(path + ": not a detached clear-signed document (no signed content)");
  }
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  std::unique_ptr<STACK_OF(X509), StackFree> signers(sk_X509_new_null());
  if (!store || !signers || X509_STORE_add_cert(store.get(), ca) != 1 ||
      sk_X509_push(signers.get(), ca) <= 0) {
    fail("OpenSSL: cannot make a certificate store");
  }
  // The signer must be the CA itself (PKCS7_NOINTERN: not whatever certificate the document
  // carries), and its chain must verify now, as Fast DDS 2.9 verifies with the CA as its store.
  BioPtr out = memory_bio();
  if (PKCS7_verify(p7.get(), signers.get(), store.get(), content.get(), out.get(),
                   PKCS7_TEXT | PKCS7_NOINTERN) != 1) {
    // The first error says why; the ones after it only say that verification failed.
    const unsigned long first = ERR_peek_error();
    std::string why;
    if (ERR_GET_LIB(first) == ERR_LIB_PKCS7) {
      switch (ERR_GET_REASON(first)) {
        case PKCS7_R_DIGEST_FAILURE:
          why = "the content is not what was signed";
          break;
        case PKCS7_R_SIGNER_CERTIFICATE_NOT_FOUND:
          why = "the signer is not that CA";
          break;
        case PKCS7_R_NO_CONTENT:
          why = "no signed content";
          break;
        case PKCS7_R_CERTIFICATE_VERIFY_ERROR: {
          // The reason is the error's data, e.g. "Verify error:unsuitable certificate purpose"
          // for a CA whose keyUsage lacks digitalSignature.
          const char* data = nullptr;
          int data_flags = 0;
          ERR_peek_error_data(&data, &data_flags);
          why = std::string("the signer's certificate does not verify") +
                ((data != nullptr && (data_flags & ERR_TXT_STRING) != 0) ? std::string(": ") + data
                                                                         : std::string());
          break;
        }
        default:
          break;
      }
    }
    if (why.empty()) why = openssl_errors();
    openssl_errors();
    throw SecurityError(path + ": signature does not verify against " + ca_path +
                        " (altered, or signed by another CA)" + (why.empty() ? "" : ": " + why));
  }
  return bio_text(out.get());
}

}  // namespace taut::security::detail
