package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;

/**
 * A real PostgreSQL server for the tests, started from the Debian package's binaries
 * ({@code initdb}, {@code pg_ctl}, {@code postgres} in {@code /usr/lib/postgresql/<n>/bin}, or
 * on PATH) in a temporary folder: its own cluster, password authentication (SCRAM), listening on
 * 127.0.0.1 at a free port and on a unix socket in that folder. As root, the server runs as
 * {@code nobody} (PostgreSQL refuses to run as root). One server per JVM ({@link #shared()}),
 * a fresh database per test ({@link #newDatabase}); stopped and removed when the JVM ends.
 *
 * <p>Without the binaries the calling test is skipped with the reason and the Debian package
 * ({@code postgresql}); under {@code CI=true} it fails instead.
 */
public final class PostgresServer {

    /** The superuser the cluster is made with. */
    public static final String USER = "macs";

    private static PostgresServer shared;
    private static final AtomicInteger DATABASES = new AtomicInteger();

    private final Path bin;
    private final Path dir;
    private final int port;
    private final String password;
    private final boolean asNobody;

    private PostgresServer(Path bin, Path dir, int port, String password, boolean asNobody) {
        this.bin = bin;
        this.dir = dir;
        this.port = port;
        this.password = password;
        this.asNobody = asNobody;
    }

    /** The binaries' folder, or null where PostgreSQL is not installed. */
    public static Path binaries() {
        String override = System.getenv("MACS_PG_BIN");
        if (override != null && Files.isExecutable(Path.of(override, "pg_ctl"))) {
            return Path.of(override);
        }
        Path debian = Path.of("/usr/lib/postgresql");
        if (Files.isDirectory(debian)) {
            try (Stream<Path> s = Files.list(debian)) {
                Path best = s.filter(p -> Files.isExecutable(p.resolve("bin/pg_ctl")) && Files.isExecutable(p.resolve("bin/initdb")))
                        .max(Comparator.comparingInt(p -> version(p.getFileName().toString()))).orElse(null);
                if (best != null) {
                    return best.resolve("bin");
                }
            } catch (IOException e) {
                return null;
            }
        }
        for (String d : System.getenv().getOrDefault("PATH", "").split(":")) {
            if (!d.isEmpty() && Files.isExecutable(Path.of(d, "pg_ctl")) && Files.isExecutable(Path.of(d, "initdb"))) {
                return Path.of(d);
            }
        }
        return null;
    }

    private static int version(String s) {
        try {
            return Integer.parseInt(s);
        } catch (NumberFormatException e) {
            return 0;
        }
    }

    /**
     * The JVM's server, started on first use; skips the calling test (fails it under CI=true)
     * where PostgreSQL is not installed.
     */
    public static synchronized PostgresServer shared() {
        if (shared == null) {
            Path bin = binaries();
            if (bin == null) {
                String why = "PostgreSQL server binaries (initdb, pg_ctl) not found: install the Debian package postgresql"
                        + " (apt-get install postgresql; learning-modules/ci/packages lists it)";
                if ("true".equals(System.getenv("CI"))) {
                    fail(why + " (CI=true)");
                }
                assumeTrue(false, why);
            }
            try {
                shared = start(bin);
            } catch (IOException | InterruptedException e) {
                throw new IllegalStateException("starting PostgreSQL from " + bin + " failed: " + e.getMessage(), e);
            }
            PostgresServer s = shared;
            Runtime.getRuntime().addShutdownHook(new Thread(s::stop, "postgres-stop"));
        }
        return shared;
    }

    private static PostgresServer start(Path bin) throws IOException, InterruptedException {
        boolean root = "root".equals(System.getProperty("user.name"));
        // not under the tests' @TempDir (root-only): nobody must be able to enter it
        Path dir = Files.createTempDirectory(Path.of("/tmp"), "macs-pg-");
        String password = "pw-" + Long.toHexString(Double.doubleToLongBits(Math.random()));
        Path pwfile = dir.resolve("initdb.pw");
        Files.writeString(pwfile, password + "\n", StandardCharsets.UTF_8);
        if (root) {
            chown(dir);
            chown(pwfile);
        }
        Files.setPosixFilePermissions(dir, PosixFilePermissions.fromString("rwx------"));
        run(root, List.of(bin.resolve("initdb").toString(), "-D", dir.resolve("data").toString(), "-U", USER,
                "--pwfile=" + pwfile, "--auth=scram-sha-256", "-E", "UTF8", "--no-locale", "--no-sync"), dir, 120);
        Files.delete(pwfile);
        IOException last = null;
        for (int attempt = 0; attempt < 3; attempt++) {
            int port = ModuleProcesses.freePort();
            PostgresServer s = new PostgresServer(bin, dir, port, password, root);
            try {
                run(root, List.of(bin.resolve("pg_ctl").toString(), "-D", dir.resolve("data").toString(), "-l",
                        dir.resolve("server.log").toString(), "-w", "-t", "60", "-o",
                        "-p " + port + " -k " + dir + " -c listen_addresses=127.0.0.1 -c fsync=on"
                                + " -c synchronous_commit=on -c max_connections=60 -c shared_buffers=16MB", "start"),
                        dir, 90);
                return s;
            } catch (IOException e) {
                last = e; // most likely the port was taken meanwhile: another one
            }
        }
        throw last;
    }

    private static void chown(Path p) throws IOException, InterruptedException {
        Process pr = new ProcessBuilder("chown", "nobody:nogroup", p.toString()).redirectErrorStream(true).start();
        String out = new String(pr.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (pr.waitFor() != 0) {
            throw new IOException("chown nobody " + p + ": " + out);
        }
    }

    private static String run(boolean asNobody, List<String> command, Path dir, int seconds)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        if (asNobody) {
            cmd.addAll(List.of("runuser", "-u", "nobody", "--"));
        }
        cmd.addAll(command);
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true);
        Process p = pb.start();
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new IOException(String.join(" ", cmd) + " did not end within " + seconds + " s:\n" + out);
        }
        if (p.exitValue() != 0) {
            String log = Files.exists(dir.resolve("server.log")) ? Files.readString(dir.resolve("server.log")) : "";
            throw new IOException(String.join(" ", cmd) + " ended with " + p.exitValue() + ":\n" + out + log);
        }
        return out;
    }

    public int port() {
        return port;
    }

    public String user() {
        return USER;
    }

    public String password() {
        return password;
    }

    /** The folder holding the unix socket (psql's {@code -h}). */
    public Path socketFolder() {
        return dir;
    }

    /** The JDBC URL of database {@code name}. */
    public String jdbcURL(String name) {
        return "jdbc:postgresql://127.0.0.1:" + port + "/" + name;
    }

    /** Creates a new empty database; @return its name */
    public String newDatabase(String prefix) {
        String name = (prefix + "_" + DATABASES.incrementAndGet()).toLowerCase().replaceAll("[^a-z0-9_]", "_");
        Properties p = new Properties();
        p.setProperty("user", USER);
        p.setProperty("password", password);
        try (Connection c = DriverManager.getConnection(jdbcURL("postgres"), p); Statement st = c.createStatement()) {
            st.execute("CREATE DATABASE " + name);
        } catch (SQLException e) {
            throw new IllegalStateException("CREATE DATABASE " + name + ": " + e.getMessage(), e);
        }
        return name;
    }

    /** A file holding the password (first line), readable by this JVM, in {@code folder}. */
    public Path passwordFile(Path folder) throws IOException {
        Path f = folder.resolve("postgres.password");
        Files.writeString(f, password + "\n", StandardCharsets.UTF_8);
        return f;
    }

    /**
     * The command line of {@code psql} (the client of the Debian package, not ours) asking
     * {@code sql} of database {@code db} over the unix socket, unaligned, tab-separated, no
     * header; the password goes in the environment ({@link #psqlEnvironment()}).
     */
    public List<String> psql(String db, String sql) {
        Path client = bin.resolve("psql");
        String psql = Files.isExecutable(client) ? client.toString() : "psql";
        return List.of(psql, "-X", "-q", "-v", "ON_ERROR_STOP=1", "-A", "-t", "-F", "\t", "-h", dir.toString(),
                "-p", String.valueOf(port), "-U", USER, "-d", db, "-c", sql);
    }

    /** The environment psql needs: the password. */
    public Map<String, String> psqlEnvironment() {
        return Map.of("PGPASSWORD", password);
    }

    /** Stops the server at once and removes its folder. */
    public synchronized void stop() {
        try {
            run(asNobody, List.of(bin.resolve("pg_ctl").toString(), "-D", dir.resolve("data").toString(), "-m", "immediate",
                    "-w", "stop"), dir, 60);
        } catch (IOException | InterruptedException e) {
            // already stopped, or the JVM is ending: the folder goes anyway
        }
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // a leftover temporary folder
        }
    }
}
