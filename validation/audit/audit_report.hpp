// reports/audit/report.md of `dem2d audit`: what was run and with which settings, the table
// of every quantity sorted by |change| / band with each band's origin, and per study its
// baseline and new curves on the same axes (FIG.png beside report.md).
#pragma once
#include "validation/audit/audit_run.hpp"

namespace dem2d::audit {

void write_audit_report(const AuditOptions& o, const AuditResult& r);

}  // namespace dem2d::audit
