package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/** Where the database is, how the password is found, and that it is never shown. */
class DatabaseLocationTest {

    @TempDir
    Path dir;

    @Test
    void aFolderHoldsTheSqliteFileAndAFileNamesItself() throws Exception {
        assertEquals(dir.resolve("repo").resolve(DatabaseLocation.SQLITE_FILE),
                DatabaseLocation.sqlite(dir.resolve("repo")).sqliteFile());
        assertEquals(dir.resolve("x.sqlite"), DatabaseLocation.sqlite(dir.resolve("x.sqlite")).sqliteFile());
        Path existing = Files.writeString(dir.resolve("plain"), "");
        assertEquals(existing, DatabaseLocation.sqlite(existing).sqliteFile());
        assertEquals(DatabaseLocation.Dialect.SQLITE, DatabaseLocation.jdbc("jdbc:sqlite:" + dir.resolve("y.db"), null, null)
                .dialect());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> DatabaseLocation.jdbc("jdbc:mysql://h/db?password=hunter2", "u", null));
        assertFalse(e.getMessage().contains("hunter2"), e.getMessage());
    }

    @Test
    void thePasswordIsNeverShown() {
        DatabaseLocation l = DatabaseLocation.jdbc("jdbc:postgresql://h:5432/macs?ssl=true&password=hunter2", "macs", "s3cret");
        for (String shown : new String[] {l.toString(), l.description()}) {
            assertFalse(shown.contains("hunter2") || shown.contains("s3cret"), shown);
            assertTrue(shown.startsWith("PostgreSQL jdbc:postgresql://h:5432/macs?ssl=true&password=***"), shown);
            assertTrue(shown.endsWith(" as macs"), shown);
        }
    }

    @Test
    void thePasswordComesFromTheFileElseTheEnvironment() throws Exception {
        Path f = Files.writeString(dir.resolve("pw"), "first line\r\nsecond\n");
        assertEquals("first line", DatabaseLocation.password(f, Map.of(DatabaseLocation.PASSWORD_VARIABLE, "env")));
        assertEquals("env", DatabaseLocation.password(null, Map.of(DatabaseLocation.PASSWORD_VARIABLE, "env")));
        assertNull(DatabaseLocation.password(null, Map.of()));
    }

    @Test
    void theModulesParametersAreReadOnceAndNamedWhenWrong() throws Exception {
        Path pw = Files.writeString(dir.resolve("pw"), "from file\n");
        AffordanceRepresentationRepository.Settings s = AffordanceRepresentationRepository.Settings.of(ParameterProvider.of(
                Map.of("JdbcURL", "jdbc:postgresql://h/macs", "JdbcPasswordFile", pw.toString())),
                Map.of(DatabaseLocation.USER_VARIABLE, "envuser", DatabaseLocation.PASSWORD_VARIABLE, "env"));
        assertEquals("envuser", s.database().user());
        assertEquals("from file", s.database().password());
        assertEquals(FeedbackPolicy.DEFAULT, s.policy());
        assertNull(s.importFrom());
        ParameterException none = assertThrows(ParameterException.class,
                () -> AffordanceRepresentationRepository.Settings.of(ParameterProvider.of(Map.of()), Map.of()));
        assertEquals("RepositoryLocation", none.getParameter());
        ParameterException rate = assertThrows(ParameterException.class, () -> AffordanceRepresentationRepository.Settings
                .of(ParameterProvider.of(Map.of("RepositoryLocation", dir.toString(), "DoubtfulFailureRate", "1.5")), Map.of()));
        assertEquals("DoubtfulFailureRate", rate.getParameter());
        ParameterException url = assertThrows(ParameterException.class, () -> AffordanceRepresentationRepository.Settings
                .of(ParameterProvider.of(Map.of("JdbcURL", "postgres://h/db")), Map.of()));
        assertEquals("JdbcURL", url.getParameter());
        ParameterException file = assertThrows(ParameterException.class, () -> AffordanceRepresentationRepository.Settings
                .of(ParameterProvider.of(Map.of("JdbcURL", "jdbc:postgresql://h/db", "JdbcPasswordFile",
                        dir.resolve("missing").toString())), Map.of()));
        assertEquals("JdbcPasswordFile", file.getParameter());
        ParameterException unknown = assertThrows(ParameterException.class, () -> AffordanceRepresentationRepository.PARAMETERS
                .check(ParameterProvider.of(Map.of("RepositoryLocation", dir.toString(), "StoreLocation", "x"))));
        assertEquals("StoreLocation", unknown.getParameter());
    }
}
