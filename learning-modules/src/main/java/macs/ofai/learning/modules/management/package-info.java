/**
 * Management of the learning architecture's modules (spec 3.2): reading and validating LAModule
 * config files against {@code dtd/moduleConfig.dtd}, creating a module, starting a registry where
 * none runs, binding and unbinding the module ({@link macs.ofai.learning.modules.management.ModuleManager});
 * where they meet and how they talk ({@link macs.ofai.learning.modules.management.RmiEndpoints}):
 * plain RMI on loopback, TLS 1.3 with mutual authentication across hosts
 * ({@link macs.ofai.learning.modules.management.DeploymentTls} and its socket factories), with the
 * deployment's certificates made by {@link macs.ofai.learning.modules.management.DeploymentCertificates}
 * (DESIGN.md section 9, security model).
 */
package macs.ofai.learning.modules.management;
