package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.modules.repository.DatabaseLocation;

/**
 * The database clients we did not write, {@code sqlite3} and {@code psql}, asking the repository's
 * database a question as a planner in another language would. A missing client skips the test
 * with the Debian package that brings it (fails it under CI=true).
 */
public final class ForeignClients {

    private ForeignClients() {
    }

    /**
     * The rows {@code sql} gives on database {@code l} (tab-separated columns, no header), asked by
     * sqlite3 for SQLite and by psql for a database of {@code server}.
     */
    public static List<String> query(DatabaseLocation l, String sql) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        ProcessBuilder pb;
        if (l.dialect() == DatabaseLocation.Dialect.SQLITE) {
            require("sqlite3", "sqlite3");
            cmd.addAll(List.of("sqlite3", "-batch", "-bail", "-noheader", "-separator", "\t", l.sqliteFile().toString(), sql));
            pb = new ProcessBuilder(cmd);
        } else {
            PostgresServer s = PostgresServer.shared();
            String db = l.jdbcURL().substring(l.jdbcURL().lastIndexOf('/') + 1);
            cmd.addAll(s.psql(db, sql));
            require(cmd.get(0), "postgresql-client");
            pb = new ProcessBuilder(cmd);
            pb.environment().putAll(s.psqlEnvironment());
        }
        Process p = pb.redirectErrorStream(true).start();
        p.getOutputStream().close();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(60, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            fail(cmd.get(0) + " did not answer within 60 s");
        }
        assertEquals(0, p.exitValue(), String.join(" ", cmd) + ":\n" + out);
        return out.lines().filter(line -> !line.isEmpty()).toList();
    }

    private static void require(String tool, String debianPackage) {
        boolean found = tool.contains("/") ? Files.isExecutable(Path.of(tool)) : onPath(tool);
        if (!found) {
            String why = tool + " is missing: install the Debian package " + debianPackage + " (apt-get install "
                    + debianPackage + ")";
            if ("true".equals(System.getenv("CI"))) {
                fail(why + " (CI=true)");
            }
            assumeTrue(false, why);
        }
    }

    private static boolean onPath(String tool) {
        for (String d : System.getenv().getOrDefault("PATH", "").split(":")) {
            if (!d.isEmpty() && Files.isExecutable(Path.of(d, tool))) {
                return true;
            }
        }
        return false;
    }
}
