package macs.ofai.tools;

import java.util.List;
import java.util.Set;

/** Parameter names every module accepts, read by ModuleManager rather than by the module. */
public final class ModuleParameters {

    /**
     * {@code AdmittedPackages}: packages, comma- or space-separated, beyond the project's
     * ({@code macs.ofai}) whose classes this config may name (as Type, Partitioner, …) and whose
     * objects may cross RMI into this module's JVM.
     */
    public static final String ADMITTED_PACKAGES = "AdmittedPackages";

    /**
     * {@code TlsKeyStore}: this host's PKCS12 key store (its private key and the certificate the
     * deployment's CA issued for it), relative to the config file. Default: none, which is allowed
     * only where RegistryHost is a loopback address (or {@link #PLAIN_RMI_ON_NETWORK} is true).
     * Given, every RMI endpoint of the JVM speaks TLS 1.3 with mutual authentication.
     */
    public static final String TLS_KEY_STORE = "TlsKeyStore";

    /**
     * {@code TlsTrustStore}: the PKCS12 trust store holding the deployment's CA certificate,
     * relative to the config file; required with {@link #TLS_KEY_STORE}. Default: none.
     */
    public static final String TLS_TRUST_STORE = "TlsTrustStore";

    /**
     * {@code TlsPasswordFile}: a file, readable by its owner only, whose first line is the password
     * of both stores, relative to the config file. Default: none; exactly one of this and
     * {@link #TLS_PASSWORD_ENV} goes with {@link #TLS_KEY_STORE}.
     */
    public static final String TLS_PASSWORD_FILE = "TlsPasswordFile";

    /**
     * {@code TlsPasswordEnv}: the name of an environment variable holding the stores' password.
     * Default: none (see {@link #TLS_PASSWORD_FILE}).
     */
    public static final String TLS_PASSWORD_ENV = "TlsPasswordEnv";

    /**
     * {@code TlsDeniedSerials}: a file of certificate serial numbers (hexadecimal, one a line,
     * {@code #} comments) that are refused although the CA issued them; re-read when it changes.
     * Default: none (every certificate of the CA that is valid is accepted).
     */
    public static final String TLS_DENIED_SERIALS = "TlsDeniedSerials";

    /**
     * {@code PlainRmiOnNetwork}: {@code true} lets a module whose RegistryHost is not a loopback
     * address run plain RMI without TLS, for a closed lab network only; a warning is logged at every
     * start. Default: false (such a config is refused at start).
     */
    public static final String PLAIN_RMI_ON_NETWORK = "PlainRmiOnNetwork";

    /** The TLS parameters, in the order a message lists them. */
    public static final List<String> TLS = List.of(TLS_KEY_STORE, TLS_TRUST_STORE, TLS_PASSWORD_FILE,
            TLS_PASSWORD_ENV, TLS_DENIED_SERIALS);

    /** The reserved names. */
    public static final Set<String> RESERVED = Set.of(ADMITTED_PACKAGES, TLS_KEY_STORE, TLS_TRUST_STORE,
            TLS_PASSWORD_FILE, TLS_PASSWORD_ENV, TLS_DENIED_SERIALS, PLAIN_RMI_ON_NETWORK);

    private ModuleParameters() {
    }
}
