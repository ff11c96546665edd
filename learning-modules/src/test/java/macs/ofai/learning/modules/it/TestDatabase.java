package macs.ofai.learning.modules.it;

import java.io.IOException;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.SQLException;

import macs.ofai.learning.modules.repository.DatabaseLocation;

/**
 * The two databases the repository runs on, for tests parameterised over both: SQLite in a
 * folder of the test, or a fresh database on the JVM's {@link PostgresServer} (the test is
 * skipped, or fails under CI=true, where PostgreSQL is not installed).
 */
public enum TestDatabase {
    SQLITE, POSTGRESQL;

    /** A new, empty database for one test; {@code dir} is the test's temporary folder. */
    public DatabaseLocation location(Path dir, String name) {
        if (this == SQLITE) {
            return DatabaseLocation.sqlite(dir.resolve(name));
        }
        PostgresServer s = PostgresServer.shared();
        return DatabaseLocation.jdbc(s.jdbcURL(s.newDatabase(name)), s.user(), s.password());
    }

    /** A plain JDBC connection to {@code l}, for looking at the tables as another program would. */
    public static Connection connect(DatabaseLocation l) throws SQLException {
        java.util.Properties p = new java.util.Properties();
        if (l.user() != null) {
            p.setProperty("user", l.user());
            p.setProperty("password", l.password());
        }
        return DriverManager.getConnection(l.jdbcURL(), p);
    }

    /**
     * The parameters naming database {@code l} in an AffordanceRepresentationRepository config
     * file, the password written to a file in {@code dir}.
     */
    public static String parameters(DatabaseLocation l, Path dir) throws IOException {
        if (l.dialect() == DatabaseLocation.Dialect.SQLITE) {
            return "    <Parameter name=\"RepositoryLocation\">" + l.sqliteFile().getParent() + "</Parameter>\n";
        }
        Path pw = PostgresServer.shared().passwordFile(dir);
        return "    <Parameter name=\"JdbcURL\">" + l.jdbcURL() + "</Parameter>\n"
                + "    <Parameter name=\"JdbcUser\">" + l.user() + "</Parameter>\n"
                + "    <Parameter name=\"JdbcPasswordFile\">" + pw + "</Parameter>\n";
    }
}
