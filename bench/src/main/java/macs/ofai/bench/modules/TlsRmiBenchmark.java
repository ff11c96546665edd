package macs.ofai.bench.modules;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.LocateRegistry;
import java.rmi.registry.Registry;
import java.rmi.server.RMIClientSocketFactory;
import java.rmi.server.RMIServerSocketFactory;
import java.rmi.server.UnicastRemoteObject;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import javax.rmi.ssl.SslRMIClientSocketFactory;
import javax.rmi.ssl.SslRMIServerSocketFactory;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.DeploymentCertificates;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/**
 * The cost of TLS on RMI (DESIGN.md 9): durable adds (every TrajectorySet on disk, forced, before
 * the call returns) and a simple call ({@code getID()}) per second into an ApplicationSpacesModule
 * over loopback, {@code transport=plain} (plain RMI, as a loopback-only deployment runs) against
 * {@code transport=tls} (the deployment's TLS: TLS 1.3 with mutual authentication, the deployment's
 * CA, the certificate naming 127.0.0.1, made with DeploymentCertificates at setup) and, as the peer
 * a user would otherwise pick, {@code transport=jdk-ssl}: the JDK's own {@code javax.rmi.ssl}
 * factories with the same key and trust stores, TLS 1.3 and client authentication required. The
 * calls reuse RMI's open connection, as modules do; {@link TlsHandshakeBenchmark} measures a new
 * connection.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar modules.TlsRmiBenchmark -f 1 -wi 2 -i 3
 * </pre>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Djava.rmi.server.hostname=127.0.0.1"})
@Warmup(iterations = 2, time = 3)
@Measurement(iterations = 3, time = 5)
public class TlsRmiBenchmark {

    @Param({"plain", "tls", "jdk-ssl"})
    public String transport;

    private Path dir;
    private Registry registry;
    private ApplicationSpacesModule module;
    private ApplicationSpacesModuleInterface stub;
    private TrajectorySet template;
    private final AtomicLong counter = new AtomicLong();

    /**
     * Makes a deployment CA and a host folder naming 127.0.0.1 in {@code dir}, and returns that
     * host's TLS (both ends of a loopback benchmark use it).
     */
    static DeploymentTls loopbackTls(Path dir) throws Exception {
        DeploymentCertificates certs = new DeploymentCertificates(dir.resolve("certs"));
        certs.createCa("bench", DeploymentCertificates.CA_DAYS, false);
        certs.createHost("bench", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
        return DeploymentTls.load(TlsSettings.fromFolder(certs.hostFolder("bench")));
    }

    /**
     * The JDK's plain JSSE context for the host folder {@code host}: its key, the trust store's CA,
     * TLS 1.3.
     */
    static SSLContext jdkContext(Path host) throws Exception {
        char[] pw = Files.readAllLines(host.resolve(DeploymentCertificates.PASSWORD)).get(0).toCharArray();
        KeyStore ks = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(host.resolve(DeploymentCertificates.KEY_STORE))) {
            ks.load(in, pw);
        }
        KeyStore ts = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(host.resolve(DeploymentCertificates.TRUST_STORE))) {
            ts.load(in, pw);
        }
        KeyManagerFactory kmf = KeyManagerFactory.getInstance("PKIX");
        kmf.init(ks, pw);
        TrustManagerFactory tmf = TrustManagerFactory.getInstance("PKIX");
        tmf.init(ts);
        SSLContext c = SSLContext.getInstance("TLSv1.3");
        c.init(kmf.getKeyManagers(), tmf.getTrustManagers(), null);
        return c;
    }

    @Setup(Level.Trial)
    public void start() throws Exception {
        dir = Files.createTempDirectory("tls-bench");
        RMIClientSocketFactory jdkClient = null;
        RMIServerSocketFactory jdkServer = null;
        if (transport.equals("tls")) {
            DeploymentTls.install(loopbackTls(dir));
        } else if (transport.equals("jdk-ssl")) {
            loopbackTls(dir);
            SSLContext.setDefault(jdkContext(dir.resolve("certs/bench")));
            jdkClient = new SslRMIClientSocketFactory();
            jdkServer = new SslRMIServerSocketFactory(SSLContext.getDefault(), null, new String[] {"TLSv1.3"}, true);
        }
        int port;
        try (var s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        registry = jdkServer != null ? LocateRegistry.createRegistry(port, jdkClient, jdkServer)
                : RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        Map<String, String> p = new HashMap<>();
        p.put("ID", "bench");
        p.put("ModuleLocationWriter", dir.resolve("bench").toString());
        p.put("MediatypeWriter", "filesystem");
        p.put("ApplicationSpacesModuleWriterPackage", "DEFAULT");
        module = new ApplicationSpacesModule(ParameterProvider.of(p, "ApplicationSpacesModule"));
        Remote exported = jdkServer != null ? UnicastRemoteObject.exportObject(module, 0, jdkClient, jdkServer)
                : RmiEndpoints.export(module, "127.0.0.1");
        registry.rebind("ApplicationSpacesModule", exported);
        stub = jdkServer != null ? (ApplicationSpacesModuleInterface) LocateRegistry.getRegistry("127.0.0.1", port,
                jdkClient).lookup("ApplicationSpacesModule") : lookup(port);
        template = ApplicationSpacesModuleRmiBenchmark.set("template", 4, 64);
    }

    private static ApplicationSpacesModuleInterface lookup(int port) throws RemoteException, NotBoundException {
        return RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    private TrajectorySet next() {
        return ApplicationSpacesModuleRmiBenchmark.copy(template, "s" + counter.incrementAndGet());
    }

    /** One durable add of a set of 4 channels × 64 samples. */
    @Benchmark
    public void durableAdd() throws RemoteException {
        stub.addTrajectorySet("bench space", next());
    }

    /** One call with a small reply and no work behind it. */
    @Benchmark
    public String simpleCall() throws RemoteException {
        return stub.getID();
    }

    @TearDown(Level.Trial)
    public void stop() throws IOException {
        UnicastRemoteObject.unexportObject(module, true);
        UnicastRemoteObject.unexportObject(registry, true);
        module.close();
        ApplicationSpacesModuleRmiBenchmark.removeLater(dir);
    }
}
