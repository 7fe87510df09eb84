#include "hdmm/emla/drivetrain.hpp"

namespace hdmm::emla {

DrivetrainConstants::DrivetrainConstants(const EmlaParams& p)
    : compliance_m_N(1.0 / p.seriesStiffness_N_m()),
      voltage_limit_V(p.voltageLimit_V()),
      screw(p.screw),
      gearbox(p.gearbox),
      planetary(p.planetary),
      inverter(p.inverter, p.dc_bus_voltage_V) {}

template void mechanicalSide(const EmlaParams&, const DrivetrainConstants&,
                             const LoadPoint<double>&, EmlaSample<double>&);
template void mechanicalSide(const EmlaParams&, const DrivetrainConstants&, const LoadPoint<Dual>&,
                             EmlaSample<Dual>&);
template void electricalSide(const EmlaParams&, const DrivetrainConstants&,
                             const EvaluationOptions&, const double&, const double&,
                             EmlaSample<double>&);
template void electricalSide(const EmlaParams&, const DrivetrainConstants&,
                             const EvaluationOptions&, const Dual&, const Dual&, EmlaSample<Dual>&);
template EmlaSample<double> steadyState(const EmlaParams&, const double&, const double&,
                                        const EvaluationOptions&);
template EmlaSample<Dual> steadyState(const EmlaParams&, const Dual&, const Dual&,
                                      const EvaluationOptions&);
template std::vector<EmlaSample<double>> evaluateSeries(const EmlaParams&, const EvaluationOptions&,
                                                        double, const std::vector<double>&,
                                                        const std::vector<double>&,
                                                        const std::vector<double>&);
template std::vector<EmlaSample<Dual>> evaluateSeries(const EmlaParams&, const EvaluationOptions&,
                                                      double, const std::vector<Dual>&,
                                                      const std::vector<Dual>&,
                                                      const std::vector<Dual>&);

}  // namespace hdmm::emla
