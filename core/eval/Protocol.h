#pragma once
// The evaluation's vocabulary: which inputs (protocols of paper §5.1) go to which methods.
//   close      200 draws of N(mu, Sigma) fitted to the training measurements
//   k (2, 4)   draws on the ellipsoid at Mahalanobis distance k
//   real       the digital measurements of held-out registered subjects (truth mesh known)
//   meas       ANSUR II tape measurements of real people (no mesh; mapped measurements only)
//   fa         feature analysis alone, clamped at l (Allen et al.)
//   sgplvm     shared GPLVM from measurements to PCA weights (Ek et al.)
//   pca        our stage 1 (an ablation); full: our stage 1 + stage 2

#include <string>
#include <vector>

namespace mensura::eval {

struct Protocol {
  enum class Kind { Close, Shell, Real, Meas };
  Kind kind = Kind::Close;
  double k = 0.0; // Shell only: the Mahalanobis radius

  std::string name() const; // "close", "2", "4", "2.5", "real", "meas"
  bool hasTruthMesh() const { return kind == Kind::Real; }
  bool isSynthetic() const { return kind == Kind::Close || kind == Kind::Shell; }
  friend bool operator==(const Protocol&, const Protocol&) = default;
};

enum class Method { FeatureAnalysis, Sgplvm, Pca, Full };

const char* toString(Method method); // "fa", "sgplvm", "pca", "full"

// "close,2,4,real,meas" -> protocols in that order; a number is a shell radius (> 0).
// Throws std::invalid_argument naming the bad item, or for a repeated one or an empty list.
std::vector<Protocol> parseProtocols(const std::string& list);
// "fa,sgplvm,pca,full" -> methods in that order; same errors.
std::vector<Method> parseMethods(const std::string& list);

} // namespace mensura::eval
