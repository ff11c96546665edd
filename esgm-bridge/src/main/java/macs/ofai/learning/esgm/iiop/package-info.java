/**
 * The bridge's IIOP transport across hosts (DESIGN.md sections 9 and 10): plain IIOP only to
 * loopback addresses; to any other address IIOP over TLS 1.3 with mutual authentication, through
 * JacORB's SSL support (SSLIOP profiles, {@code corbaloc:ssliop:} URLs) with socket factories that
 * speak the deployment's TLS ({@link macs.ofai.learning.modules.management.DeploymentTls}: the same
 * CA, deny list and peer checks as the RMI endpoints).
 */
package macs.ofai.learning.esgm.iiop;
