#pragma once

#include "kinematics/dhlink.h"

#include <QJsonDocument>
#include <QString>

#include <vector>

/// DH.json → links and joint values:
///   {"links": [{"theta_deg": …, "d": …, "a": …, "alpha_deg": …, "type": "revolute|prismatic",
///               "q": …}, …]}
/// Omitted numbers are 0 and the type defaults to revolute. q adds to θ (degrees) for revolute
/// links and to d (metres) for prismatic ones; it is returned in radians / metres.
namespace dhjson {

/// False and a one-line, translated `error` (naming the link) on failure.
bool parse(const QJsonDocument &document, std::vector<marionette::DhLink> *links,
           std::vector<double> *q, QString *error);

/// Reads and parses. `error` does not name the file (callers prefix it).
bool readFile(const QString &path, std::vector<marionette::DhLink> *links, std::vector<double> *q,
              QString *error);

} // namespace dhjson
