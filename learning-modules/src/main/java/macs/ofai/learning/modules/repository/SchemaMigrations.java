package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import macs.ofai.learning.modules.repository.DatabaseLocation.Dialect;

/**
 * The repository's schema as versioned SQL scripts shipped in the jar
 * ({@code schema/<dialect>/V1.sql}, {@code V2.sql}, … beside this class), applied in order at
 * start, each in one transaction together with its row in {@code schema_version} (version,
 * description = the script's first comment line, SHA-256 of the script, when). A database whose
 * applied scripts differ from the shipped ones (another SHA-256) or that is at a version this
 * program does not know is refused, never changed. Scripts are split into statements at a
 * {@code ;} that ends a line.
 *
 * <p>Two programs starting on one database at once cannot both migrate it: SQLite's write lock
 * (an IMMEDIATE transaction) and, on PostgreSQL, a transaction-scoped advisory lock let one in at
 * a time; the second then finds the versions applied.
 */
public final class SchemaMigrations {

    /** A shipped script. */
    record Script(int version, String description, String sha256, List<String> statements) {
    }

    /** PostgreSQL advisory lock key of the migration ("MACSARR1" as a number). */
    private static final long PG_LOCK = 0x4d41435341525231L;

    private SchemaMigrations() {
    }

    /** The schema version this program's scripts reach. */
    public static int latest(Dialect dialect) throws RepositoryException {
        return scripts(dialect).size();
    }

    /** The shipped scripts of {@code dialect}, V1 first. */
    static List<Script> scripts(Dialect dialect) throws RepositoryException {
        List<Script> out = new ArrayList<>();
        for (int v = 1; ; v++) {
            String name = "schema/" + dialect.folder() + "/V" + v + ".sql";
            try (InputStream in = SchemaMigrations.class.getResourceAsStream(name)) {
                if (in == null) {
                    break;
                }
                String text = new String(in.readAllBytes(), StandardCharsets.UTF_8);
                out.add(new Script(v, description(text), sha256(text.getBytes(StandardCharsets.UTF_8)), statements(text)));
            } catch (IOException e) {
                throw new RepositoryException("cannot read the shipped migration " + name + ": " + e.getMessage(), e);
            }
        }
        if (out.isEmpty()) {
            throw new RepositoryException("no migration scripts for " + dialect + " in the jar");
        }
        return out;
    }

    /**
     * Brings the database of {@code c} to the latest version.
     *
     * @param c    a connection in auto-commit mode; left in auto-commit mode
     * @param name the database's description for messages
     * @return the versions applied now (empty where it was up to date)
     * @throws RepositoryException if a script fails (that version is not applied), or the database
     *                             holds other or newer versions
     */
    public static List<Integer> migrate(Connection c, Dialect dialect, String name) throws RepositoryException {
        List<Script> scripts = scripts(dialect);
        List<Integer> applied = new ArrayList<>();
        try {
            c.setAutoCommit(false);
            try {
                for (Script s : scripts) {
                    lock(c, dialect);
                    Map<Integer, String> present = present(c, dialect, name, scripts);
                    if (present.containsKey(s.version())) {
                        c.commit();
                        continue;
                    }
                    try (Statement st = c.createStatement()) {
                        for (String sql : s.statements()) {
                            st.execute(sql);
                        }
                    } catch (SQLException e) {
                        throw new RepositoryException(name + ": migration V" + s.version() + " (" + s.description()
                                + ") failed: " + e.getMessage(), e);
                    }
                    try (PreparedStatement ins = c.prepareStatement(
                            "INSERT INTO schema_version (version, description, sha256, applied_at) VALUES (?, ?, ?, ?)")) {
                        ins.setInt(1, s.version());
                        ins.setString(2, s.description());
                        ins.setString(3, s.sha256());
                        ins.setLong(4, System.currentTimeMillis());
                        ins.executeUpdate();
                    }
                    c.commit();
                    applied.add(s.version());
                }
            } catch (SQLException | RepositoryException | RuntimeException e) {
                c.rollback();
                throw e;
            } finally {
                c.setAutoCommit(true);
            }
        } catch (SQLException e) {
            throw new RepositoryException(name + ": migrating the schema failed: " + e.getMessage(), e);
        }
        return applied;
    }

    /**
     * The version the database of {@code c} is at, after checking that it holds only the shipped
     * scripts (for readers, which never migrate).
     *
     * @throws RepositoryException if it has no schema yet, or other or newer versions
     */
    public static int check(Connection c, Dialect dialect, String name) throws RepositoryException {
        List<Script> scripts = scripts(dialect);
        try {
            Map<Integer, String> present = present(c, dialect, name, scripts);
            if (present.isEmpty()) {
                throw new RepositoryException(name + ": holds no affordance repository (no schema_version)");
            }
            return present.keySet().stream().mapToInt(Integer::intValue).max().orElse(0);
        } catch (SQLException e) {
            throw new RepositoryException(name + ": reading schema_version failed: " + e.getMessage(), e);
        }
    }

    private static void lock(Connection c, Dialect dialect) throws SQLException {
        try (Statement st = c.createStatement()) {
            if (dialect == Dialect.POSTGRESQL) {
                st.execute("SELECT pg_advisory_xact_lock(" + PG_LOCK + ")");
            }
            // the version table exists before any script, so that the lock and the check below have one
            st.execute("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, description TEXT NOT NULL,"
                    + " sha256 TEXT NOT NULL, applied_at BIGINT NOT NULL)");
            if (dialect == Dialect.SQLITE) {
                // take the write lock now: a second process waits here until this transaction ends
                st.executeUpdate("DELETE FROM schema_version WHERE version < 0");
            }
        }
    }

    /** The applied versions with their SHA-256, each checked against the shipped script. */
    private static Map<Integer, String> present(Connection c, Dialect dialect, String name, List<Script> scripts)
            throws SQLException, RepositoryException {
        Map<Integer, String> out = new TreeMap<>();
        if (!hasVersionTable(c, dialect)) {
            return out;
        }
        try (Statement st = c.createStatement(); ResultSet rs = st.executeQuery("SELECT version, sha256 FROM schema_version")) {
            while (rs.next()) {
                out.put(rs.getInt(1), rs.getString(2));
            }
        }
        for (Map.Entry<Integer, String> e : out.entrySet()) {
            int v = e.getKey();
            if (v < 1 || v > scripts.size()) {
                throw new RepositoryException(name + ": the database is at schema version " + v
                        + ", which this program does not know (it knows 1.." + scripts.size()
                        + "): it was written by a newer program; refusing to use it");
            }
            if (!scripts.get(v - 1).sha256().equals(e.getValue())) {
                throw new RepositoryException(name + ": schema version " + v + " was applied from another script (SHA-256 "
                        + e.getValue() + ", shipped " + scripts.get(v - 1).sha256() + "); refusing to use it");
            }
        }
        return out;
    }

    private static boolean hasVersionTable(Connection c, Dialect dialect) throws SQLException {
        String sql = dialect == Dialect.SQLITE
                ? "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'"
                : "SELECT count(*) FROM information_schema.tables WHERE table_name = 'schema_version'"
                        + " AND table_schema = current_schema()";
        try (Statement st = c.createStatement(); ResultSet rs = st.executeQuery(sql)) {
            return rs.next() && rs.getInt(1) > 0;
        }
    }

    /** The first comment line, without "-- " and the "Vn: " prefix. */
    private static String description(String text) {
        for (String line : text.split("\n")) {
            String l = line.strip();
            if (l.startsWith("--")) {
                String d = l.substring(2).strip();
                int colon = d.indexOf(':');
                return colon > 0 && d.substring(0, colon).matches("V\\d+") ? d.substring(colon + 1).strip() : d;
            }
        }
        return "";
    }

    /** The statements of a script: comment lines dropped, split at a ';' ending a line. */
    static List<String> statements(String text) {
        List<String> out = new ArrayList<>();
        StringBuilder b = new StringBuilder();
        for (String line : text.split("\n")) {
            String l = line.stripTrailing();
            if (l.strip().startsWith("--") || l.isBlank()) {
                continue;
            }
            b.append(l).append('\n');
            if (l.endsWith(";")) {
                out.add(b.substring(0, b.length() - 2));
                b.setLength(0);
            }
        }
        if (!b.toString().isBlank()) {
            out.add(b.toString());
        }
        return out;
    }

    static String sha256(byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("the JDK has no SHA-256", e);
        }
    }
}
