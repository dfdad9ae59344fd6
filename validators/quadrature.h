// Deterministic quadrature for the validators: Gauss-Legendre rules and the integral of a
// density over a (θ, φ) cell of the sphere, subdivided for sharp lobes.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "models/frame.h"
#include "models/gauss_legendre.h"

namespace shadecheck {

// n-point Gauss-Legendre nodes and weights on [0, 1] (models/gauss_legendre.h).
struct GaussLegendreRule : QuadratureRule {
    explicit GaussLegendreRule(int n) : QuadratureRule(gaussLegendre(n)) {}
};

// A (θ, φ) cell of the sphere, split into `subdivisions`² sub-cells for the rule's tensor product.
struct CellQuadrature {
    double theta0, theta1, phi0, phi1;
    int subdivisions;
    const GaussLegendreRule* rule;

    std::size_t nodeCount() const {
        const std::size_t n = rule->nodes.size() * static_cast<std::size_t>(subdivisions);
        return n * n;
    }

    // Calls visit(w) at each node, in the order weightedSum expects the values.
    template <typename Visit>
    void forEachNode(Visit&& visit) const {
        const double dTheta = (theta1 - theta0) / subdivisions, dPhi = (phi1 - phi0) / subdivisions;
        for (int a = 0; a < subdivisions; ++a)
            for (double nodeTheta : rule->nodes) {
                const double theta = theta0 + dTheta * (a + nodeTheta);
                const double sinTheta = std::sin(theta), cosTheta = std::cos(theta);
                for (int b = 0; b < subdivisions; ++b)
                    for (double nodePhi : rule->nodes)
                        visit(sphericalDirection(sinTheta, cosTheta, phi0 + dPhi * (b + nodePhi)));
            }
    }

    // ∫∫ density(w) sinθ dθ dφ over the cell, from the density at the nodes (forEachNode's order).
    double weightedSum(std::span<const double> values) const {
        const double dTheta = (theta1 - theta0) / subdivisions, dPhi = (phi1 - phi0) / subdivisions;
        std::size_t next = 0;
        double sum = 0.0;
        for (int a = 0; a < subdivisions; ++a)
            for (std::size_t i = 0; i < rule->nodes.size(); ++i) {
                const double sinTheta = std::sin(theta0 + dTheta * (a + rule->nodes[i]));
                double ring = 0.0;
                for (int b = 0; b < subdivisions; ++b)
                    for (double weight : rule->weights) ring += weight * values[next++];
                sum += rule->weights[i] * sinTheta * ring;
            }
        return sum * dTheta * dPhi;
    }
};

// ∫∫ density(w) sinθ dθ dφ over θ ∈ [theta0, theta1], φ ∈ [phi0, phi1], split into
// `subdivisions`² sub-cells with the rule's tensor product on each.
template <typename Density>
double integrateCell(const Density& density, double theta0, double theta1, double phi0, double phi1,
                     int subdivisions, const GaussLegendreRule& rule) {
    const CellQuadrature cell{theta0, theta1, phi0, phi1, subdivisions, &rule};
    std::vector<double> values;
    values.reserve(cell.nodeCount());
    cell.forEachNode([&](const Vec3<double>& w) { values.push_back(density(w)); });
    return cell.weightedSum(values);
}

}  // namespace shadecheck
