package macs.ofai.learning.modules.repository;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.ReentrantLock;

import macs.ofai.learning.modules.repository.DatabaseLocation.Dialect;

/**
 * The repository's JDBC connections: one writer, used by one transaction at a time, and a few
 * readers, each transaction on them seeing one committed state (SQLite in WAL mode: a read
 * transaction; PostgreSQL: REPEATABLE READ, read-only). A connection that broke (SQL state class
 * 08) is replaced; a read is then tried once more, a write is not (the caller cannot know whether
 * it committed, so it is reported as failed).
 *
 * <p>SQLite connections run with {@code journal_mode=WAL}, {@code synchronous=FULL} (a commit is
 * on disk when it returns), {@code foreign_keys=ON} and a 30 s busy timeout; the writer begins
 * IMMEDIATE transactions, so two processes writing one file wait for each other instead of
 * failing half-way.
 */
final class Connections implements AutoCloseable {

    /** One piece of work inside a transaction. */
    interface Work<T> {
        T run(Connection c) throws SQLException, RepositoryException;
    }

    static final int READERS = 4;
    private static final int BUSY_TIMEOUT_MILLIS = 30_000;

    private final DatabaseLocation location;
    private final boolean writable;
    private final ReentrantLock writeLock = new ReentrantLock(true);
    private Connection writer;
    private final BlockingQueue<Connection> idleReaders = new ArrayBlockingQueue<>(READERS);
    private final AtomicInteger openReaders = new AtomicInteger();
    private final List<Connection> allReaders = new ArrayList<>();
    private volatile boolean closed;

    /**
     * Connects: opens (for SQLite: creates where {@code writable}) the database and checks that
     * it runs in the modes above.
     *
     * @throws RepositoryException if it cannot be reached, or (SQLite, not writable) does not exist
     */
    Connections(DatabaseLocation location, boolean writable) throws RepositoryException {
        this.location = location;
        this.writable = writable;
        if (location.dialect() == Dialect.SQLITE) {
            Path file = location.sqliteFile();
            if (!writable && !Files.isRegularFile(file)) {
                throw new RepositoryException(file + ": no affordance repository database here");
            }
            try {
                if (writable && file.getParent() != null) {
                    Files.createDirectories(file.getParent());
                }
            } catch (java.io.IOException e) {
                throw new RepositoryException(file.getParent() + ": cannot create the folder of the database: " + e, e);
            }
        }
        if (writable) {
            writeLock.lock();
            try {
                writer = open(true);
            } finally {
                writeLock.unlock();
            }
        }
    }

    DatabaseLocation location() {
        return location;
    }

    /**
     * Runs {@code work} in one write transaction and commits; acknowledged (returns) only when the
     * commit returned.
     *
     * @throws RepositoryException if the work or the commit fails (then it was rolled back)
     */
    <T> T write(String what, Work<T> work) throws RepositoryException {
        if (!writable) {
            throw new RepositoryException(location.description() + ": opened for reading only; cannot " + what);
        }
        writeLock.lock();
        try {
            Connection c = writer();
            try {
                c.setAutoCommit(false);
                T result = work.run(c);
                c.commit();
                return result;
            } catch (SQLException e) {
                rollbackQuietly(c);
                if (broken(e)) {
                    closeQuietly(c);
                    writer = null;
                }
                throw new RepositoryException(location.description() + ": " + what + " failed: " + e.getMessage(), e);
            } catch (RepositoryException | RuntimeException e) {
                rollbackQuietly(c);
                throw e;
            } finally {
                if (writer != null) {
                    try {
                        writer.setAutoCommit(true);
                    } catch (SQLException e) {
                        closeQuietly(writer);
                        writer = null;
                    }
                }
            }
        } finally {
            writeLock.unlock();
        }
    }

    /** Runs {@code work} on the writer connection outside any transaction (migrations). */
    <T> T withWriter(Work<T> work) throws RepositoryException {
        writeLock.lock();
        try {
            Connection c = writer();
            try {
                return work.run(c);
            } catch (SQLException e) {
                throw new RepositoryException(location.description() + ": " + e.getMessage(), e);
            }
        } finally {
            writeLock.unlock();
        }
    }

    /** The writer connection, opened again where it broke; the write lock is held. */
    private Connection writer() throws RepositoryException {
        ensureOpen();
        if (writer == null) {
            writer = open(true);
        }
        return writer;
    }

    /**
     * Runs {@code work} in one read transaction (one committed state throughout).
     *
     * @throws RepositoryException if the database cannot be read
     */
    <T> T read(String what, Work<T> work) throws RepositoryException {
        for (int attempt = 0; ; attempt++) {
            ensureOpen();
            Connection c = takeReader();
            boolean keep = true;
            try {
                T result = work.run(c);
                c.commit();
                return result;
            } catch (SQLException e) {
                rollbackQuietly(c);
                if (broken(e)) {
                    keep = false;
                    if (attempt == 0) {
                        continue;
                    }
                }
                throw new RepositoryException(location.description() + ": " + what + " failed: " + e.getMessage(), e);
            } catch (RepositoryException | RuntimeException e) {
                rollbackQuietly(c);
                throw e;
            } finally {
                giveBack(c, keep);
            }
        }
    }

    private Connection takeReader() throws RepositoryException {
        Connection c = idleReaders.poll();
        if (c != null) {
            return c;
        }
        if (openReaders.incrementAndGet() <= READERS) {
            try {
                Connection opened = open(false);
                synchronized (allReaders) {
                    allReaders.add(opened);
                }
                return opened;
            } catch (RepositoryException e) {
                openReaders.decrementAndGet();
                throw e;
            }
        }
        openReaders.decrementAndGet();
        try {
            return idleReaders.take();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new RepositoryException(location.description() + ": interrupted while waiting for a connection");
        }
    }

    private void giveBack(Connection c, boolean keep) {
        if (keep && !closed && idleReaders.offer(c)) {
            return;
        }
        closeQuietly(c);
        synchronized (allReaders) {
            allReaders.remove(c);
        }
        openReaders.decrementAndGet();
    }

    private Connection open(boolean forWriting) throws RepositoryException {
        try {
            Connection c;
            if (location.dialect() == Dialect.SQLITE) {
                Properties p = new Properties();
                p.setProperty("journal_mode", "WAL");
                p.setProperty("synchronous", "FULL");
                p.setProperty("foreign_keys", "true");
                p.setProperty("busy_timeout", String.valueOf(BUSY_TIMEOUT_MILLIS));
                p.setProperty("transaction_mode", forWriting ? "IMMEDIATE" : "DEFERRED");
                c = DriverManager.getConnection(location.jdbcURL(), p);
                checkSqliteModes(c);
                if (!forWriting) {
                    try (Statement st = c.createStatement()) {
                        st.execute("PRAGMA query_only = true");
                    }
                }
            } else {
                Properties p = location.properties();
                p.setProperty("ApplicationName", "macs-affordance-repository");
                p.setProperty("connectTimeout", "20");
                // a batch of inserts as one multi-row statement: one round trip per batch
                p.setProperty("reWriteBatchedInserts", "true");
                c = DriverManager.getConnection(location.jdbcURL(), p);
                if (!forWriting) {
                    c.setReadOnly(true);
                    c.setTransactionIsolation(Connection.TRANSACTION_REPEATABLE_READ);
                }
            }
            c.setAutoCommit(forWriting);
            return c;
        } catch (SQLException e) {
            throw new RepositoryException(location.description() + ": cannot connect: " + e.getMessage(), e);
        }
    }

    private void checkSqliteModes(Connection c) throws SQLException, RepositoryException {
        try (Statement st = c.createStatement()) {
            String journal;
            try (ResultSet rs = st.executeQuery("PRAGMA journal_mode")) {
                journal = rs.next() ? rs.getString(1) : "";
            }
            int sync;
            try (ResultSet rs = st.executeQuery("PRAGMA synchronous")) {
                sync = rs.next() ? rs.getInt(1) : -1;
            }
            if (!"wal".equalsIgnoreCase(journal) || sync != 2) {
                c.close();
                throw new RepositoryException(location.description() + ": runs with journal_mode=" + journal
                        + ", synchronous=" + sync + " instead of WAL and FULL (2); a file system that cannot hold a WAL?");
            }
        }
    }

    /** The SQLite modes in force on the writer: journal mode and synchronous level, for tests and status. */
    String sqliteModes() throws RepositoryException {
        return withWriter(c -> {
            try (Statement st = c.createStatement();
                 ResultSet j = st.executeQuery("PRAGMA journal_mode")) {
                String journal = j.next() ? j.getString(1) : "";
                try (Statement st2 = c.createStatement(); ResultSet s = st2.executeQuery("PRAGMA synchronous")) {
                    return "journal_mode=" + journal + " synchronous=" + (s.next() ? s.getInt(1) : -1);
                }
            }
        });
    }

    private void ensureOpen() throws RepositoryException {
        if (closed) {
            throw new RepositoryException(location.description() + ": closed");
        }
    }

    private static boolean broken(SQLException e) {
        String state = e.getSQLState();
        return state != null && state.startsWith("08");
    }

    private static void rollbackQuietly(Connection c) {
        try {
            if (!c.getAutoCommit()) {
                c.rollback();
            }
        } catch (SQLException e) {
            // the connection is gone; the transaction with it
        }
    }

    private static void closeQuietly(Connection c) {
        try {
            c.close();
        } catch (SQLException e) {
            // closing a broken connection: nothing more to do
        }
    }

    @Override
    public void close() {
        closed = true;
        writeLock.lock();
        try {
            if (writer != null) {
                closeQuietly(writer);
                writer = null;
            }
        } finally {
            writeLock.unlock();
        }
        Connection c;
        while ((c = idleReaders.poll()) != null) {
            closeQuietly(c);
        }
        synchronized (allReaders) {
            allReaders.forEach(Connections::closeQuietly);
            allReaders.clear();
        }
    }
}
