package macs.ofai.learning.modules.management;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.tools.ModuleParameters;
import macs.ofai.tools.ParameterProvider;

/**
 * Where a module of a deployment across hosts runs, and what follows for its config (DESIGN 9):
 * the supervisor of its host ({@code up --host NAME}) passes the host's address, the host's
 * certificate folder and the address of every process of the deployment, and ModuleManager derives
 * from the unchanged LAModule file
 * <ul>
 * <li>the RegistryHost: a loopback RegistryHost becomes the host's address (the port kept);</li>
 * <li>the TLS parameters ({@code TlsKeyStore}, {@code TlsTrustStore}, {@code TlsPasswordFile},
 * {@code TlsDeniedSerials}) from the certificate folder, where the file names none;</li>
 * <li>every parameter that names a module of the deployment on loopback ({@code //127.0.0.1/ID},
 * {@code //localhost:2099/ID}) names it at its host's address instead; and an ESGM location
 * {@code corbaloc::127.0.0.1:PORT/KEY} of a program of the deployment that is ready on that port
 * names its host, over TLS ({@code corbaloc:ssliop:1.2@address:PORT/KEY}) where this host has
 * its certificates.</li>
 * </ul>
 * So {@code certs}, a copy of each host's folder, and {@code up --host NAME} on each host is the
 * whole procedure: no config is edited by hand. Passed as system properties
 * ({@value #HOST_ADDRESS}, {@value #TLS}, {@value #ENDPOINTS}).
 *
 * @param hostAddress this host's address
 * @param tls         this host's certificate folder, or null (plain RMI: loopback or a declared lab network)
 * @param endpoints   ID of each process of the deployment (and {@code port:N} of each program ready
 *                    on a port) to its host's address
 */
public record Placement(String hostAddress, Path tls, Map<String, String> endpoints) {

    /** System property: this host's address. */
    public static final String HOST_ADDRESS = "macs.deployment.hostAddress";
    /** System property: this host's certificate folder. */
    public static final String TLS = "macs.deployment.tls";
    /** System property: {@code ID=address,port:N=address,...}. */
    public static final String ENDPOINTS = "macs.deployment.endpoints";

    private static final Pattern RMI_URL = Pattern.compile("//(127\\.0\\.0\\.1|localhost|\\[::1\\])(:\\d+)?/([^/\\s]+)");
    private static final Pattern CORBALOC = Pattern.compile("corbaloc::(?:1\\.\\d@)?(127\\.0\\.0\\.1|localhost):(\\d+)/");

    public Placement {
        endpoints = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(endpoints));
    }

    /** The placement this JVM was started with (by a supervisor of a host), if any. */
    public static Optional<Placement> ofThisJvm() {
        String host = System.getProperty(HOST_ADDRESS);
        if (host == null || host.isBlank()) {
            return Optional.empty();
        }
        String tls = System.getProperty(TLS);
        Map<String, String> endpoints = new LinkedHashMap<>();
        String all = System.getProperty(ENDPOINTS, "");
        for (String e : all.split(",")) {
            int eq = e.lastIndexOf('=');
            if (eq > 0) {
                endpoints.put(e.substring(0, eq), e.substring(eq + 1));
            }
        }
        return Optional.of(new Placement(host, tls == null || tls.isBlank() ? null : Path.of(tls), endpoints));
    }

    /** The JVM options that pass this placement on. */
    public List<String> jvmOptions() {
        List<String> out = new ArrayList<>();
        out.add("-D" + HOST_ADDRESS + "=" + hostAddress);
        if (tls != null) {
            out.add("-D" + TLS + "=" + tls.toAbsolutePath());
        }
        List<String> e = new ArrayList<>();
        endpoints.forEach((k, v) -> e.add(k + "=" + v));
        out.add("-D" + ENDPOINTS + "=" + String.join(",", e));
        return out;
    }

    /** {@code config} as it applies on this host (see the class comment). */
    public ModuleConfig apply(ModuleConfig config) {
        String registryHost = config.registryHost();
        RmiEndpoints.RegistryAddress a = RmiEndpoints.RegistryAddress.parse(registryHost);
        if (RmiEndpoints.isLoopback(a.host())) {
            int colon = registryHost.lastIndexOf(':');
            boolean port = colon > 0 && registryHost.substring(colon + 1).matches("\\d+") && !registryHost.endsWith("]");
            registryHost = hostAddress + (port ? registryHost.substring(colon) : "");
        }
        ParameterProvider p = config.parameters();
        Map<String, ParameterProvider.Value> values = new LinkedHashMap<>();
        for (String name : p.names()) {
            String text = p.value(name).orElse("");
            values.put(name, new ParameterProvider.Value(rewrite(text), p.lineOf(name)));
        }
        boolean namesTls = p.names().stream().anyMatch(n -> n.startsWith("Tls"));
        if (tls != null && !namesTls) {
            Path f = tls.toAbsolutePath();
            values.put(ModuleParameters.TLS_KEY_STORE.name(), new ParameterProvider.Value(
                    f.resolve(DeploymentCertificates.KEY_STORE).toString(), 0));
            values.put(ModuleParameters.TLS_TRUST_STORE.name(), new ParameterProvider.Value(
                    f.resolve(DeploymentCertificates.TRUST_STORE).toString(), 0));
            values.put(ModuleParameters.TLS_PASSWORD_FILE.name(), new ParameterProvider.Value(
                    f.resolve(DeploymentCertificates.PASSWORD).toString(), 0));
            values.put(ModuleParameters.TLS_DENIED_SERIALS.name(), new ParameterProvider.Value(
                    f.resolve(DeploymentCertificates.DENIED_SERIALS).toString(), 0));
        }
        ParameterProvider derived = new ParameterProvider(values, p.getSource(), p.getType(), p.getModuleID(),
                registryHost, 0);
        return new ModuleConfig(config.file(), config.type(), config.typeLine(), registryHost, config.registryHostLine(),
                config.id(), config.idLine(), derived);
    }

    /** {@code text} with the loopback URLs of the deployment's processes at their hosts. */
    String rewrite(String text) {
        Matcher m = RMI_URL.matcher(text);
        StringBuilder b = new StringBuilder();
        while (m.find()) {
            String at = endpoints.get(m.group(3));
            m.appendReplacement(b, Matcher.quoteReplacement(at == null ? m.group()
                    : "//" + at + (m.group(2) == null ? "" : m.group(2)) + "/" + m.group(3)));
        }
        m.appendTail(b);
        Matcher c = CORBALOC.matcher(b.toString());
        StringBuilder out = new StringBuilder();
        while (c.find()) {
            String at = endpoints.get("port:" + c.group(2));
            c.appendReplacement(out, Matcher.quoteReplacement(at == null ? c.group()
                    : "corbaloc:" + (tls != null ? "ssliop:1.2@" : ":") + at + ":" + c.group(2) + "/"));
        }
        c.appendTail(out);
        return out.toString();
    }

    /**
     * The placement of the processes of {@code d} on {@code host}: its address, its certificate
     * folder {@code tls} (or null), the address of every process with a host.
     */
    static Placement of(Deployment d, String host, Path tls) {
        Map<String, String> endpoints = new LinkedHashMap<>();
        for (Deployment.Process p : d.processes()) {
            String address = p.host() == null ? null : d.hosts().get(p.host());
            if (address == null) {
                continue;
            }
            endpoints.put(p.id(), address);
            if (p instanceof Deployment.Program pr && pr.ready() != null && pr.ready().startsWith("port:")) {
                endpoints.put(pr.ready(), address);
            }
        }
        return new Placement(d.hosts().get(host), tls, endpoints);
    }
}
