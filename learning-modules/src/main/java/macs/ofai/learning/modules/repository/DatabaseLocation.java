package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Objects;
import java.util.Properties;

/**
 * Where the repository's database is and how to log in: an SQLite file (embedded, the default) or
 * a PostgreSQL server (shared by the hosts whose planners and executors read it). The password is
 * held only to connect: {@link #toString()} and {@link #description()} never show it, nor a
 * password written into the URL.
 *
 * @param dialect  SQLITE or POSTGRESQL
 * @param jdbcURL  the JDBC URL ({@code jdbc:sqlite:<file>} or {@code jdbc:postgresql://host[:port]/db})
 * @param user     the user to log in as, or null (the driver's default)
 * @param password the password, or null
 */
public record DatabaseLocation(Dialect dialect, String jdbcURL, String user, String password) {

    /** The file name of the embedded database inside a {@code RepositoryLocation} folder. */
    public static final String SQLITE_FILE = "affordances.sqlite";

    /** Environment variable naming the user where no {@code JdbcUser} is configured. */
    public static final String USER_VARIABLE = "MACS_REPOSITORY_USER";
    /** Environment variable holding the password where no {@code JdbcPasswordFile} is configured. */
    public static final String PASSWORD_VARIABLE = "MACS_REPOSITORY_PASSWORD";

    /** The SQL dialects the repository speaks, each with its own migration scripts. */
    public enum Dialect {
        SQLITE("sqlite"), POSTGRESQL("postgresql");

        private final String folder;

        Dialect(String folder) {
            this.folder = folder;
        }

        /** The folder of its migration scripts under {@code schema/}. */
        public String folder() {
            return folder;
        }
    }

    public DatabaseLocation {
        Objects.requireNonNull(dialect, "dialect");
        Objects.requireNonNull(jdbcURL, "jdbcURL");
    }

    /**
     * The embedded database: {@code file} itself where it names an existing file or ends in
     * {@code .sqlite} or {@code .db}, else {@value #SQLITE_FILE} in the folder {@code file}.
     */
    public static DatabaseLocation sqlite(Path file) {
        Path f = file.toAbsolutePath().normalize();
        String name = f.getFileName() == null ? "" : f.getFileName().toString();
        if (!Files.isRegularFile(f) && !name.endsWith(".sqlite") && !name.endsWith(".db")) {
            f = f.resolve(SQLITE_FILE);
        }
        return new DatabaseLocation(Dialect.SQLITE, "jdbc:sqlite:" + f, null, null);
    }

    /**
     * The database of a JDBC URL, with credentials.
     *
     * @throws IllegalArgumentException for a URL of neither {@code jdbc:postgresql:} nor {@code jdbc:sqlite:}
     */
    public static DatabaseLocation jdbc(String url, String user, String password) {
        String u = url.strip();
        if (u.startsWith("jdbc:postgresql:")) {
            return new DatabaseLocation(Dialect.POSTGRESQL, u, user, password);
        }
        if (u.startsWith("jdbc:sqlite:")) {
            return sqlite(Path.of(u.substring("jdbc:sqlite:".length())));
        }
        throw new IllegalArgumentException("'" + redact(u) + "' is not a jdbc:postgresql: or jdbc:sqlite: URL");
    }

    /**
     * The password in {@code passwordFile} (its first line, without the line end) where given,
     * else the environment's {@value #PASSWORD_VARIABLE}, else null.
     *
     * @throws IOException if the file cannot be read
     */
    public static String password(Path passwordFile, Map<String, String> environment) throws IOException {
        if (passwordFile != null) {
            String text = Files.readString(passwordFile, StandardCharsets.UTF_8);
            int end = text.indexOf('\n');
            String line = end < 0 ? text : text.substring(0, end);
            return line.endsWith("\r") ? line.substring(0, line.length() - 1) : line;
        }
        return environment.get(PASSWORD_VARIABLE);
    }

    /** The SQLite file; only for {@link Dialect#SQLITE}. */
    public Path sqliteFile() {
        if (dialect != Dialect.SQLITE) {
            throw new IllegalStateException(description() + " is not an SQLite database");
        }
        return Path.of(jdbcURL.substring("jdbc:sqlite:".length()));
    }

    /** The connection properties: user and password where given. */
    Properties properties() {
        Properties p = new Properties();
        if (user != null) {
            p.setProperty("user", user);
        }
        if (password != null) {
            p.setProperty("password", password);
        }
        return p;
    }

    /** Kind, URL (any password in it removed) and user: safe for logs and messages. */
    public String description() {
        String d = (dialect == Dialect.SQLITE ? "SQLite " : "PostgreSQL ") + redact(jdbcURL);
        return user == null ? d : d + " as " + user;
    }

    /** The URL with the value of any {@code password=} parameter replaced by {@code ***}. */
    static String redact(String url) {
        return url.replaceAll("(?i)(password=)[^&;]*", "$1***");
    }

    @Override
    public String toString() {
        return description();
    }
}
