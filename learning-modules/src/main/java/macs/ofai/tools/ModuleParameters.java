package macs.ofai.tools;

import java.nio.file.Path;
import java.util.List;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;

/** The parameters every module accepts, read by ModuleManager rather than by the module. */
public final class ModuleParameters {

    /**
     * {@code AdmittedPackages}: packages, comma- or space-separated, beyond the project's
     * ({@code macs.ofai}) whose classes this config may name (as Type, Partitioner, …) and whose
     * objects may cross RMI into this module's JVM.
     */
    public static final Parameter<List<String>> ADMITTED_PACKAGES = Parameter.list("AdmittedPackages")
            .absentMeans("macs.ofai only")
            .description("packages beyond macs.ofai whose classes the file may name and whose objects may cross "
                    + "RMI into the module's JVM");

    /**
     * {@code TlsKeyStore}: this host's PKCS12 key store (its private key and the certificate the
     * deployment's CA issued for it). Given, every RMI endpoint of the JVM speaks TLS 1.3 with
     * mutual authentication; absent, plain RMI, which ModuleManager allows only where RegistryHost is
     * a loopback address (or {@link #PLAIN_RMI_ON_NETWORK} is true).
     */
    public static final Parameter<Path> TLS_KEY_STORE = Parameter.path("TlsKeyStore")
            .absentMeans("none: plain RMI, on a loopback RegistryHost only")
            .description("this host's PKCS12 key store (its key and the certificate the deployment's CA issued for"
                    + " it); given, every RMI endpoint of the JVM speaks TLS 1.3 with mutual authentication");

    /** {@code TlsTrustStore}: the PKCS12 trust store holding the deployment's CA certificate. */
    public static final Parameter<Path> TLS_TRUST_STORE = Parameter.path("TlsTrustStore")
            .absentMeans("none")
            .description("PKCS12 trust store holding the deployment's CA certificate (with TlsKeyStore)");

    /** {@code TlsPasswordFile}: a file, readable by its owner only, whose first line is the stores' password. */
    public static final Parameter<Path> TLS_PASSWORD_FILE = Parameter.path("TlsPasswordFile")
            .absentMeans("none")
            .description("file (readable by its owner only) whose first line is the password of both stores;"
                    + " or TlsPasswordEnv");

    /** {@code TlsPasswordEnv}: the name of an environment variable holding the stores' password. */
    public static final Parameter<String> TLS_PASSWORD_ENV = Parameter.string("TlsPasswordEnv")
            .within(s -> s.matches("[A-Za-z_][A-Za-z0-9_]*"), "letters, digits and _")
            .absentMeans("none")
            .description("environment variable holding the password of both stores; or TlsPasswordFile");

    /**
     * {@code TlsDeniedSerials}: a file of certificate serial numbers (hexadecimal, one a line,
     * {@code #} comments) refused although the CA issued them; re-read when it changes.
     */
    public static final Parameter<Path> TLS_DENIED_SERIALS = Parameter.path("TlsDeniedSerials")
            .absentMeans("none denied")
            .description("file of denied certificate serials (hexadecimal, one a line), re-read when it changes");

    /**
     * {@code PlainRmiOnNetwork}: {@code true} lets a module whose RegistryHost is not a loopback
     * address run plain RMI without TLS, for a closed lab network only; a warning at every start.
     */
    public static final Parameter<Boolean> PLAIN_RMI_ON_NETWORK = Parameter.flag("PlainRmiOnNetwork")
            .withDefault(false)
            .description("true: plain RMI without TLS on a RegistryHost that is not loopback, for a closed lab"
                    + " network only (a warning at every start)");

    /** The TLS parameters' names, in the order a message lists them. */
    public static final List<String> TLS = List.of(TLS_KEY_STORE.name(), TLS_TRUST_STORE.name(),
            TLS_PASSWORD_FILE.name(), TLS_PASSWORD_ENV.name(), TLS_DENIED_SERIALS.name());

    /** The parameters of every module. */
    public static final ParameterGroup COMMON = ParameterGroup.of("Every module", ADMITTED_PACKAGES, TLS_KEY_STORE,
            TLS_TRUST_STORE, TLS_PASSWORD_FILE, TLS_PASSWORD_ENV, TLS_DENIED_SERIALS, PLAIN_RMI_ON_NETWORK);

    private ModuleParameters() {
    }
}
