package macs.ofai.bench.modules;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLServerSocket;
import javax.net.ssl.SSLSocket;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.modules.management.DeploymentTls;

/**
 * The time to open a connection on loopback and exchange one byte each way: plain TCP, against the
 * deployment's TLS 1.3 with mutual authentication (both certificates checked against the CA, the
 * deny list and the peer's address), a full handshake (the client's session is invalidated after
 * each connection) and a resumed one (the session cache at work, as when RMI reconnects). The
 * server is the deployment's {@code TlsServerSocket}, which completes the handshake before it
 * hands the connection on; the byte exchanged makes the client wait for that. The peer: the JDK's
 * own JSSE server socket with client authentication required and its client, same key and trust
 * stores ({@code jdk*}), full and resumed.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar modules.TlsHandshakeBenchmark -f 1 -wi 2 -i 3
 * </pre>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Fork(1)
@Warmup(iterations = 2, time = 3)
@Measurement(iterations = 3, time = 5)
public class TlsHandshakeBenchmark {

    private Path dir;
    private DeploymentTls tls;
    private ServerSocket plainServer;
    private ServerSocket tlsServer;
    private SSLContext jdk;
    private ServerSocket jdkServer;

    @Setup(Level.Trial)
    public void start() throws Exception {
        dir = Files.createTempDirectory("handshake-bench");
        tls = TlsRmiBenchmark.loopbackTls(dir);
        plainServer = new ServerSocket(0, 50, InetAddress.getLoopbackAddress());
        tlsServer = tls.listen(InetAddress.getLoopbackAddress(), 0, 50);
        echo(plainServer);
        echo(tlsServer);
        jdk = TlsRmiBenchmark.jdkContext(dir.resolve("certs/bench"));
        SSLServerSocket j = (SSLServerSocket) jdk.getServerSocketFactory().createServerSocket(0, 50,
                InetAddress.getLoopbackAddress());
        j.setNeedClientAuth(true);
        j.setEnabledProtocols(new String[] {"TLSv1.3"});
        jdkServer = j;
        echo(jdkServer);
    }

    /** Answers each connection's byte with one, then closes it. */
    private static void echo(ServerSocket server) {
        Thread t = new Thread(() -> {
            while (!server.isClosed()) {
                try (Socket s = server.accept()) {
                    s.setTcpNoDelay(true);
                    InputStream in = s.getInputStream();
                    OutputStream out = s.getOutputStream();
                    int b = in.read();
                    out.write(b);
                    out.flush();
                    in.read(); // the client closes
                } catch (IOException e) {
                    // closed
                }
            }
        }, "echo " + server.getLocalPort());
        t.setDaemon(true);
        t.start();
    }

    private static void exchange(Socket s) throws IOException {
        s.getOutputStream().write(1);
        s.getOutputStream().flush();
        if (s.getInputStream().read() != 1) {
            throw new IOException("no echo");
        }
    }

    @Benchmark
    public void plainConnect() throws IOException {
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), plainServer.getLocalPort())) {
            s.setTcpNoDelay(true);
            exchange(s);
        }
    }

    @Benchmark
    public void tlsFullHandshake() throws IOException {
        try (SSLSocket s = tls.connect("127.0.0.1", tlsServer.getLocalPort(), 5000)) {
            exchange(s);
            s.getSession().invalidate();
        }
    }

    @Benchmark
    public void tlsResumedHandshake() throws IOException {
        try (SSLSocket s = tls.connect("127.0.0.1", tlsServer.getLocalPort(), 5000)) {
            exchange(s);
        }
    }

    private SSLSocket jdkConnect() throws IOException {
        SSLSocket s = (SSLSocket) jdk.getSocketFactory().createSocket("127.0.0.1", jdkServer.getLocalPort());
        s.setTcpNoDelay(true);
        s.startHandshake();
        return s;
    }

    @Benchmark
    public void jdkFullHandshake() throws IOException {
        try (SSLSocket s = jdkConnect()) {
            exchange(s);
            s.getSession().invalidate();
        }
    }

    @Benchmark
    public void jdkResumedHandshake() throws IOException {
        try (SSLSocket s = jdkConnect()) {
            exchange(s);
        }
    }

    @TearDown(Level.Trial)
    public void stop() throws IOException {
        plainServer.close();
        tlsServer.close();
        jdkServer.close();
        try (var w = Files.walk(dir)) {
            w.sorted(java.util.Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
        }
    }
}
