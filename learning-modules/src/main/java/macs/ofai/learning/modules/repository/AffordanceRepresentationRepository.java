package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Affordance Representation Repository as a module (spec 4.2, 5.1.5; our specification): an
 * {@link AffordanceDatabase} served over RMI. The database is SQLite, the file
 * {@value DatabaseLocation#SQLITE_FILE} in the folder {@code RepositoryLocation} (relative to the
 * config file), or PostgreSQL where {@code JdbcURL} names one; its schema is migrated at start. A
 * store of the pre-database format in {@code ImportStore} (default: {@code RepositoryLocation})
 * is imported once. What {@link #putBehaviourAffordances} acknowledged is committed.
 *
 * <p>Parameters (each read once, in {@link Settings#of}):
 * <ul>
 * <li>{@code RepositoryLocation}: folder of the embedded SQLite database (required unless JdbcURL is given);</li>
 * <li>{@code JdbcURL}: {@code jdbc:postgresql://host[:port]/database}, the shared database instead (default none);</li>
 * <li>{@code JdbcUser}: the database user (default: the environment's {@value DatabaseLocation#USER_VARIABLE},
 * else the driver's default);</li>
 * <li>{@code JdbcPasswordFile}: a file whose first line is the password (default: the environment's
 * {@value DatabaseLocation#PASSWORD_VARIABLE}, else none); never logged;</li>
 * <li>{@code ImportStore}: folder of a pre-database store to import once (default: RepositoryLocation
 * where it holds one);</li>
 * <li>{@code DoubtfulFailureRate}: a DSG is doubtful when more than this fraction of its reported uses
 * failed, in [0, 1) (default 0.5);</li>
 * <li>{@code DoubtfulMinimumUses}: the least number of reported uses before a DSG is judged (default 10).</li>
 * </ul>
 */
public class AffordanceRepresentationRepository implements AffordanceRepresentationRepositoryInterface,
        AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(AffordanceRepresentationRepository.class);

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = new ParameterSchema()
            .optional("RepositoryLocation", ParameterSchema.Kind.PATH, "folder of the embedded SQLite database "
                    + DatabaseLocation.SQLITE_FILE + " (created where missing); required unless JdbcURL is given")
            .optional("JdbcURL", ParameterSchema.Kind.STRING, "jdbc:postgresql://host[:port]/database: the shared"
                    + " PostgreSQL database instead of SQLite (default: none)")
            .optional("JdbcUser", ParameterSchema.Kind.STRING, "the database user (default: environment "
                    + DatabaseLocation.USER_VARIABLE + ", else the driver's default)")
            .optional("JdbcPasswordFile", ParameterSchema.Kind.PATH, "a file whose first line is the password"
                    + " (default: environment " + DatabaseLocation.PASSWORD_VARIABLE + ", else none)")
            .optional("ImportStore", ParameterSchema.Kind.PATH, "folder of a store of the pre-database format to import"
                    + " once (default: RepositoryLocation where it holds one)")
            .optional("DoubtfulFailureRate", ParameterSchema.Kind.DOUBLE, "a DSG is doubtful when more than this"
                    + " fraction of its reported uses failed, in [0, 1) (default 0.5)")
            .optional("DoubtfulMinimumUses", ParameterSchema.Kind.POSITIVE_INT, "the least number of reported uses"
                    + " before a DSG is judged (default 10)")
            .rule(p -> Settings.of(p, Map.of()));

    /**
     * The parameters as read once.
     *
     * @param database the database
     * @param importFrom the folder of a pre-database store to import, or null
     * @param policy when a DSG is doubtful
     */
    record Settings(DatabaseLocation database, Path importFrom, FeedbackPolicy policy) {

        /**
         * Reads the parameters of {@code p}, the environment {@code env} supplying the defaults
         * of user and password.
         *
         * @throws macs.ofai.tools.ParameterException naming the parameter at fault
         */
        static Settings of(ParameterProvider p, Map<String, String> env) {
            Path folder = p.getOptionalPath("RepositoryLocation").orElse(null);
            String url = p.getOptionalString("JdbcURL").map(String::strip).orElse(null);
            if (folder == null && url == null) {
                throw p.error("RepositoryLocation", "missing: name the SQLite folder, or give JdbcURL");
            }
            DatabaseLocation db;
            if (url == null) {
                db = DatabaseLocation.sqlite(folder);
            } else {
                String user = p.getOptionalString("JdbcUser").orElse(env.get(DatabaseLocation.USER_VARIABLE));
                Path pwFile = p.getOptionalPath("JdbcPasswordFile").orElse(null);
                String password;
                try {
                    password = DatabaseLocation.password(pwFile, env);
                } catch (IOException e) {
                    throw p.error("JdbcPasswordFile", "cannot be read: " + e.getMessage(), e);
                }
                try {
                    db = DatabaseLocation.jdbc(url, user, password);
                } catch (IllegalArgumentException e) {
                    throw p.error("JdbcURL", e.getMessage());
                }
            }
            Path importFrom = p.getOptionalPath("ImportStore").orElse(null);
            if (importFrom == null && folder != null && AffordanceStore.present(folder)) {
                importFrom = folder;
            }
            double rate = p.getDouble("DoubtfulFailureRate", FeedbackPolicy.DEFAULT.failureRate());
            if (!(rate >= 0 && rate < 1)) {
                throw p.error("DoubtfulFailureRate", "'" + p.getString("DoubtfulFailureRate") + "' is not in [0, 1)");
            }
            int uses = p.getInt("DoubtfulMinimumUses", FeedbackPolicy.DEFAULT.minimumUses());
            return new Settings(db, importFrom, new FeedbackPolicy(rate, uses));
        }
    }

    private final String id;
    private final AffordanceDatabase db;

    /**
     * Opens (creating and migrating where needed) the database, and imports a pre-database store once.
     *
     * @throws macs.ofai.tools.ParameterException if a parameter is wrong, or the database cannot be
     *                                            opened or the store imported (naming the parameter)
     */
    public AffordanceRepresentationRepository(ParameterProvider p) {
        PARAMETERS.check(p);
        String mid = p.getModuleID();
        this.id = mid == null ? "AffordanceRepresentationRepository" : mid;
        Settings s = Settings.of(p, System.getenv());
        String parameter = p.has("JdbcURL") ? "JdbcURL" : "RepositoryLocation";
        try {
            this.db = AffordanceDatabase.open(s.database(), s.policy());
        } catch (IOException e) {
            throw p.error(parameter, e.getMessage(), e);
        }
        try {
            if (s.importFrom() != null) {
                RepositoryImport.importStore(s.importFrom(), db);
            }
            LOG.info("{}: {} at schema version {}, {} behaviours; a DSG is doubtful when more than {} of at least {}"
                    + " reported uses failed", id, s.database().description(), db.schemaVersion(), db.behaviours().size(),
                    s.policy().failureRate(), s.policy().minimumUses());
        } catch (IOException e) {
            db.close();
            throw p.error(p.has("ImportStore") ? "ImportStore" : parameter, e.getMessage(), e);
        }
    }

    /**
     * The module over an open database (for the query command, which reads a database directly
     * through the module's interface); closing the module closes it.
     */
    AffordanceRepresentationRepository(String id, AffordanceDatabase db) {
        this.id = id;
        this.db = db;
    }

    /** The database behind the module. */
    public AffordanceDatabase database() {
        return db;
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public void putBehaviourAffordances(BehaviourAffordances affordances) throws RemoteException {
        call("storing the affordances of '" + affordances.behaviour() + "'", () -> db.put(affordances));
    }

    @Override
    public boolean removeBehaviour(String behaviour) throws RemoteException {
        return call("removing '" + behaviour + "'", () -> db.remove(behaviour));
    }

    @Override
    public Set<String> getBehaviours() throws RemoteException {
        return call("listing the behaviours", db::behaviours);
    }

    @Override
    public BehaviourAffordances getBehaviourAffordances(String behaviour) throws RemoteException {
        return call("reading '" + behaviour + "'", () -> db.get(behaviour));
    }

    @Override
    public List<Affordance> getAffordances(String behaviour) throws RemoteException {
        return call("reading the affordances of '" + behaviour + "'", () -> db.affordances(behaviour));
    }

    @Override
    public AffordanceEvent getEvent(String eventID) throws RemoteException {
        return call("reading event '" + eventID + "'", () -> db.event(eventID));
    }

    @Override
    public List<OutcomePrediction> predictOutcomes(String behaviour, Set<String> cueEventIDs) throws RemoteException {
        return call("predicting", () -> db.predict(behaviour, cueEventIDs));
    }

    @Override
    public EventCharacteriser getEventCharacteriser(String behaviour, String name) throws RemoteException {
        BehaviourAffordances b = getBehaviourAffordances(behaviour);
        return b == null ? null : b.characterisers().get(name);
    }

    @Override
    public long getRevision() throws RemoteException {
        return call("reading the revision", db::revision);
    }

    @Override
    public TrackRecord reportUsage(UsageReport report) throws RemoteException {
        return call("storing a usage report", () -> db.report(report));
    }

    @Override
    public List<TrackRecord> getTrackRecords(String behaviour) throws RemoteException {
        return call("reading track records", () -> db.trackRecords(behaviour));
    }

    @Override
    public List<DoubtfulDsg> getDoubtfulDsgs() throws RemoteException {
        return call("reading the doubtful DSGs", db::doubtful);
    }

    @Override
    public List<LearningRun> getHistory(String behaviour) throws RemoteException {
        return call("reading the history", () -> db.history(behaviour));
    }

    @Override
    public RepositoryStatus getRepositoryStatus() throws RemoteException {
        return call("reading the status", () -> db.status(id));
    }

    private interface DatabaseCall<T> {
        T run() throws IOException;
    }

    private <T> T call(String what, DatabaseCall<T> c) throws RemoteException {
        try {
            return c.run();
        } catch (IOException e) {
            // the driver's exception stays here: its class is not one a client admits
            LOG.warn("{}: {} failed", id, what, e);
            throw new RemoteException(id + ": " + what + " failed: " + e.getMessage());
        }
    }

    /** Closes the database (everything acknowledged is already committed). */
    public void stopModule() {
        close();
    }

    @Override
    public void close() {
        db.close();
    }
}
