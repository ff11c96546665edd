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
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.parameters.Parameter;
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
 * <p>Parameters: the {@link Parameter} constants below (read once, in {@link Settings#of}); the
 * module README's table is generated from them.
 */
public class AffordanceRepresentationRepository implements AffordanceRepresentationRepositoryInterface,
        AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(AffordanceRepresentationRepository.class);

    /** {@code RepositoryLocation}: the folder of the embedded database. */
    public static final Parameter<Path> LOCATION = Parameter.path("RepositoryLocation")
            .absentMeans("none: give it or JdbcURL")
            .description("folder of the embedded SQLite database " + DatabaseLocation.SQLITE_FILE
                    + " (created where missing); a pre-database store found there is imported once");
    /** {@code JdbcURL}: the shared PostgreSQL database instead of SQLite. */
    public static final Parameter<String> JDBC_URL = Parameter.string("JdbcURL")
            .absentMeans("SQLite in RepositoryLocation")
            .description("jdbc:postgresql://host[:port]/database: the shared PostgreSQL database instead of SQLite");
    /** {@code JdbcUser}: the database user. */
    public static final Parameter<String> JDBC_USER = Parameter.string("JdbcUser")
            .absentMeans("environment " + DatabaseLocation.USER_VARIABLE + ", else the driver's default")
            .description("the database user");
    /** {@code JdbcPasswordFile}: the file holding the database password; never logged. */
    public static final Parameter<Path> JDBC_PASSWORD_FILE = Parameter.path("JdbcPasswordFile")
            .absentMeans("environment " + DatabaseLocation.PASSWORD_VARIABLE + ", else none")
            .description("a file whose first line is the database password (never logged)");
    /** {@code ImportStore}: a store of the pre-database format to import once. */
    public static final Parameter<Path> IMPORT_STORE = Parameter.path("ImportStore")
            .absentMeans("RepositoryLocation where it holds one")
            .description("folder of a store of the pre-database format to import once");
    /** {@code DoubtfulFailureRate}: the failed fraction beyond which a DSG is doubtful. */
    public static final Parameter<Double> DOUBTFUL_FAILURE_RATE = Parameter.decimal("DoubtfulFailureRate")
            .within(r -> r >= 0 && r < 1, "[0, 1)").withDefault(FeedbackPolicy.DEFAULT.failureRate())
            .description("a DSG is doubtful when more than this fraction of its reported uses failed");
    /** {@code DoubtfulMinimumUses}: the reported uses before a DSG is judged. */
    public static final Parameter<Integer> DOUBTFUL_MINIMUM_USES = Parameter.integer("DoubtfulMinimumUses", 1,
            Integer.MAX_VALUE).withDefault(FeedbackPolicy.DEFAULT.minimumUses())
            .description("the least number of reported uses before a DSG is judged");

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("AffordanceRepresentationRepository",
            LOCATION, JDBC_URL, JDBC_USER, JDBC_PASSWORD_FILE, IMPORT_STORE, DOUBTFUL_FAILURE_RATE, DOUBTFUL_MINIMUM_USES)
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
            Path folder = LOCATION.get(p);
            String url = JDBC_URL.get(p);
            if (folder == null && url == null) {
                throw p.error(LOCATION.name(), "missing: name the SQLite folder, or give " + JDBC_URL.name());
            }
            DatabaseLocation db;
            if (url == null) {
                db = DatabaseLocation.sqlite(folder);
            } else {
                String user = JDBC_USER.find(p).orElse(env.get(DatabaseLocation.USER_VARIABLE));
                String password;
                try {
                    password = DatabaseLocation.password(JDBC_PASSWORD_FILE.get(p), env);
                } catch (IOException e) {
                    throw p.error(JDBC_PASSWORD_FILE.name(), "cannot be read: " + e.getMessage(), e);
                }
                try {
                    db = DatabaseLocation.jdbc(url, user, password);
                } catch (IllegalArgumentException e) {
                    throw p.error(JDBC_URL.name(), e.getMessage());
                }
            }
            Path importFrom = IMPORT_STORE.get(p);
            if (importFrom == null && folder != null && AffordanceStore.present(folder)) {
                importFrom = folder;
            }
            return new Settings(db, importFrom, new FeedbackPolicy(DOUBTFUL_FAILURE_RATE.get(p), DOUBTFUL_MINIMUM_USES.get(p)));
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
        String parameter = JDBC_URL.isGiven(p) ? JDBC_URL.name() : LOCATION.name();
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
            throw p.error(IMPORT_STORE.isGiven(p) ? IMPORT_STORE.name() : parameter, e.getMessage(), e);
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
    public CuePrediction predict(String behaviour, TrajectorySet cues) throws RemoteException {
        java.util.Objects.requireNonNull(cues, "cues");
        BehaviourAffordances b = getBehaviourAffordances(behaviour);
        if (b == null) {
            throw new IllegalArgumentException("no behaviour '" + behaviour + "' in repository " + getID());
        }
        try {
            return CuePrediction.of(b, cues, "TrajectorySet '" + cues.getID() + "'");
        } catch (CueMatch.CueException e) {
            throw new IllegalArgumentException(e.getMessage(), e);
        }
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
