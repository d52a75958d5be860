saltation_add_component(analysis SOURCES nonlinear_fit.cpp transport_series.cpp transport_input.cpp saturation_fit.cpp plateau.cpp point_fit.cpp sweep_fits.cpp resampling.cpp relaxation.cpp
                        transport_sustained.cpp transport_base.cpp saturation_alternatives.cpp production_base.cpp
                        spatial_saturation.cpp periodic_relaxation.cpp estimate_json.cpp point_fit_report.cpp
                        PUBLIC_DEPS saltation::core Eigen3::Eigen nlohmann_json::nlohmann_json
                        PRIVATE_DEPS saltation::io GSL::gsl fmt::fmt Threads::Threads)
