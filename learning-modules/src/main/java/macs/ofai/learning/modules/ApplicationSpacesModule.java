package macs.ofai.learning.modules;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.rmi.RemoteException;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.locks.ReentrantLock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReaderFactory;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The Application Spaces Module (spec 3.3.1): holds the ApplicationSpaces the learning works on
 * and serves them over RMI.
 *
 * <p>Parameters: either {@code ID} (a new, empty module of that ID) or the reader trio
 * {@code ModuleLocationReader} (a folder, relative to the config file), {@code MediatypeReader}
 * ({@code filesystem}) and {@code ApplicationSpacesModuleReaderPackage} ({@code DEFAULT} for the
 * built-in readers); optionally the writer trio {@code ModuleLocationWriter},
 * {@code MediatypeWriter}, {@code ApplicationSpacesModuleWriterPackage}. Without a writer nothing
 * is saved (as the spec says).
 *
 * <p>Durability (beyond the spec): with a writer, every TrajectorySet is written to
 * ModuleLocationWriter before {@link #addTrajectorySet} returns, and every Partitioner,
 * ChannelExtractor and EventCharacteriser (with its space) before its {@code add…} returns; so a
 * killed process loses nothing it acknowledged. Where the writer location differs from the reader
 * location, the module read is first copied there whole, and a marker file
 * {@code <ModuleLocationWriter>.open} beside it says that the copy there is newer than the reader
 * location; {@link #stopModule()} writes the module and removes the marker. Started again with a
 * marker present, the module reads ModuleLocationWriter instead of ModuleLocationReader (it
 * recovers what the killed process had acknowledged). Parameter {@code PersistEachTrajectorySet}
 * ({@code true} by default) turns this off, leaving the spec's behaviour: saved on stop only.
 *
 * <p>Nothing stored is replaced unasked: where the module would replace what ModuleLocationWriter
 * already holds — a new, empty module (parameter {@code ID}), or one read from another location —
 * it refuses to start, naming the folder and parameter {@code ExistingWriterLocation}, unless that
 * says {@code backup} (the old content is renamed to {@code <ModuleLocationWriter>.backup-<date>}
 * before the first write) or {@code replace}; a new module with {@code resume} continues the module
 * stored there instead (new the first time, the same store every time after: what the deployments use). Reading and writing the same folder, and recovering
 * after a kill, replace nothing; nor does writing into an empty module folder.
 *
 * <p>Thread-safe: any number of clients may add and read at once. Durable adds of different
 * TrajectorySets run together and share their forces (group commit in the writer), adds of the
 * same set are applied in order; adding a derived object, saving and stopping wait for the adds
 * in progress.
 */
public class ApplicationSpacesModule implements ApplicationSpacesModuleInterface, AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(ApplicationSpacesModule.class);

    /** {@code ID}: the ID of a new, empty module. */
    public static final Parameter<String> ID = Parameter.string("ID").absentMeans("read the module")
            .description("the ID of a new, empty module (instead of the reader parameters)");
    /** {@code ModuleLocationReader}: the folder the module is read from. */
    public static final Parameter<Path> LOCATION_READER = Parameter.path("ModuleLocationReader")
            .absentMeans("a new module").description("the folder the module is read from");
    /** {@code MediatypeReader}: the medium read from. */
    public static final Parameter<String> MEDIUM_READER = Parameter.string("MediatypeReader")
            .description("the medium read from (filesystem)");
    /** {@code ApplicationSpacesModuleReaderPackage}: the reader package. */
    public static final Parameter<String> PACKAGE_READER = Parameter.string("ApplicationSpacesModuleReaderPackage")
            .description("the reader package (DEFAULT: the built-in readers)");
    /** {@code ModuleLocationWriter}: the folder the module is written to. */
    public static final Parameter<Path> LOCATION_WRITER = Parameter.path("ModuleLocationWriter")
            .absentMeans("nothing is saved").description("the folder the module is written to");
    /** {@code MediatypeWriter}: the medium written to. */
    public static final Parameter<String> MEDIUM_WRITER = Parameter.string("MediatypeWriter")
            .description("the medium written to (filesystem)");
    /** {@code ApplicationSpacesModuleWriterPackage}: the writer package. */
    public static final Parameter<String> PACKAGE_WRITER = Parameter.string("ApplicationSpacesModuleWriterPackage")
            .description("the writer package (DEFAULT: the built-in writers)");
    /** {@code PersistEachTrajectorySet}: write each added set before acknowledging it. */
    public static final Parameter<Boolean> PERSIST_EACH = Parameter.flag("PersistEachTrajectorySet").withDefault(true)
            .description("write every added TrajectorySet to ModuleLocationWriter before acknowledging it");
    /** {@code ExistingWriterLocation}: what to do where the first write would replace stored data. */
    public static final Parameter<String> EXISTING_WRITER_LOCATION = Parameter.choice("ExistingWriterLocation",
            "refuse", "backup", "replace", "resume").withDefault("refuse")
            .description("where ModuleLocationWriter already holds data this module would replace (a new module, or"
                    + " one read from elsewhere): refuse to start, backup (rename it to <ModuleLocationWriter>.backup-<date>"
                    + " first), replace it, or (a new module only) resume: continue the module stored there");

    private static final List<Parameter<?>> READER = List.of(LOCATION_READER, MEDIUM_READER, PACKAGE_READER);
    private static final List<Parameter<?>> WRITER = List.of(LOCATION_WRITER, MEDIUM_WRITER, PACKAGE_WRITER);

    /** The accepted parameters. */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("ApplicationSpacesModule", ID,
            LOCATION_READER, MEDIUM_READER, PACKAGE_READER, LOCATION_WRITER, MEDIUM_WRITER, PACKAGE_WRITER,
            PERSIST_EACH, EXISTING_WRITER_LOCATION).rule(ApplicationSpacesModule::checkTrios);

    private static void checkTrios(ParameterProvider p) {
        long readers = READER.stream().filter(x -> x.isGiven(p)).count();
        String readerNames = names(READER);
        if (ID.isGiven(p) && readers > 0) {
            throw p.error(ID.name(), "give ID (a new module) or the reader parameters " + readerNames + ", not both");
        }
        if (!ID.isGiven(p) && readers == 0) {
            throw p.error(ID.name(), "is missing: give ID (a new module) or " + readerNames);
        }
        if (!ID.isGiven(p) && EXISTING_WRITER_LOCATION.get(p).equals("resume")) {
            throw p.error(EXISTING_WRITER_LOCATION.name(), "resume continues the module stored at ModuleLocationWriter"
                    + " in place of a new one: it goes with ID, not with the reader parameters " + readerNames);
        }
        for (List<Parameter<?>> trio : List.of(READER, WRITER)) {
            long n = trio.stream().filter(x -> x.isGiven(p)).count();
            if (n > 0 && n < 3) {
                for (Parameter<?> x : trio) {
                    if (!x.isGiven(p)) {
                        throw p.error(x.name(), "is missing (" + names(trio) + " go together)");
                    }
                }
            }
        }
    }

    private static String names(List<Parameter<?>> ps) {
        return String.join(", ", ps.stream().map(Parameter::name).toList());
    }

    private final macs.ofai.learning.data.ApplicationSpacesModule data;
    private final ApplicationSpacesModuleWriter writer;
    private final String writerLocation;
    private final Path marker;
    private final boolean persistEach;
    /** Guards {@link #data} and the counters: readers share it, mutations hold it briefly. */
    private final ReentrantReadWriteLock lock = new ReentrantReadWriteLock();
    /** Durable adds share it while they write; derived objects, save and stop take it alone. */
    private final ReentrantReadWriteLock storeLock = new ReentrantReadWriteLock();
    /** Adds of the same TrajectorySet (by hash of space and set ID) write and apply in order. */
    private final ReentrantLock[] sameSet = new ReentrantLock[64];
    /** Adds that create a space hold it, so that two spaces differing only in case cannot both pass the check. */
    private final ReentrantLock newSpaces = new ReentrantLock();
    private final Object initialising = new Object();
    private final String existingWriterLocation;
    private final Map<String, Long> adds = new HashMap<>();
    /** The lock on {@code <ModuleLocationWriter>.lock}, held until {@link #close()}; null without a writer. */
    private final macs.ofai.tools.ProcessLock writerLock;
    private final Map<String, Map<String, Long>> partitionerRevisions = new HashMap<>();
    /** Each space's revision (under {@link #lock}): one more for every set and derived object stored. */
    private final Map<String, Long> spaceRevisions = new HashMap<>();
    /** Each space's sets by the revision they were last stored at (under {@link #lock}); those read at start: 0. */
    private final Map<String, Map<String, Long>> setRevisions = new HashMap<>();
    /** This run of the module: revisions count from 0 again in the next one. */
    private final long epoch = new java.security.SecureRandom().nextLong();
    /** How many whole copies of a space {@link #getApplicationSpace} handed out. */
    private final java.util.concurrent.atomic.AtomicLong wholeCopies = new java.util.concurrent.atomic.AtomicLong();
    private final Map<String, Map<String, Long>> extractorRevisions = new HashMap<>();
    private final Map<String, Map<String, Long>> characteriserRevisions = new HashMap<>();
    /** When each derived object ("kind/space/name") was stored by this process. */
    private final Map<String, Instant> storedAt = new HashMap<>();
    private volatile boolean closed;
    private volatile boolean writerInitialised;
    /** Whether the writer location was found free, or made free by its policy. */
    private boolean writerLocationReady;

    /**
     * Creates the module: empty, or read from ModuleLocationReader (or, after an unclean stop,
     * from ModuleLocationWriter).
     *
     * @throws macs.ofai.tools.ParameterException naming the parameter at fault, also where reading
     *         or the first write fails
     */
    public ApplicationSpacesModule(ParameterProvider p) {
        PARAMETERS.check(p);
        for (int i = 0; i < sameSet.length; i++) {
            sameSet[i] = new ReentrantLock();
        }
        this.persistEach = PERSIST_EACH.get(p);
        this.existingWriterLocation = EXISTING_WRITER_LOCATION.get(p);
        Path w = LOCATION_WRITER.get(p);
        // one writer per store, from the first instant: taken before anything is read
        this.writerLock = w == null ? null : lockWriterLocation(p, w);
        try {
            if (w != null) {
                try {
                    this.writer = ApplicationSpacesModuleWriterFactory.getWriter(MEDIUM_WRITER.get(p), PACKAGE_WRITER.get(p));
                } catch (IOException e) {
                    throw p.error(MEDIUM_WRITER.name(), e.getMessage(), e);
                }
                this.writerLocation = w.toString();
                this.marker = w.resolveSibling(w.getFileName() + ".open");
            } else {
                this.writer = null;
                this.writerLocation = null;
                this.marker = null;
            }
            boolean recovering = marker != null && Files.exists(marker);
            boolean resuming = false;
            if (recovering) {
                this.data = read(p, LOCATION_WRITER, MEDIUM_WRITER, PACKAGE_WRITER);
                LOG.info("{}: ApplicationSpacesModule {} recovered from {} (the last run did not stop cleanly): {}",
                        p.getSource(), data.getID(), writerLocation, summary(data));
            } else if (ID.isGiven(p) && existingWriterLocation.equals("resume") && holdsData(p)) {
                this.data = read(p, LOCATION_WRITER, MEDIUM_WRITER, PACKAGE_WRITER);
                resuming = true;
                LOG.info("{}: ApplicationSpacesModule {} resumed from {} ({} resume): {}", p.getSource(), data.getID(),
                        writerLocation, EXISTING_WRITER_LOCATION.name(), summary(data));
            } else if (ID.isGiven(p)) {
                this.data = new macs.ofai.learning.data.ApplicationSpacesModule(ID.get(p));
            } else {
                this.data = read(p, LOCATION_READER, MEDIUM_READER, PACKAGE_READER);
            }
            // where the writer location is not the reader location, it must hold the whole module before
            // the first set is written there incrementally; done at the first add, so that a create
            // test (ModuleManager -c) writes nothing
            boolean sameFolder = writer != null && LOCATION_READER.isGiven(p) && samePlace(LOCATION_READER.get(p), w);
            sameFolder |= resuming;
            this.writerInitialised = writer == null || !persistEach || recovering || sameFolder;
            // what the first write would replace: the writer location's content, unless it is this
            // module's own store (read from there, or recovered from there)
            this.writerLocationReady = writer == null || recovering || sameFolder
                    || !existingData(p) || existingWriterLocation.equals("replace");
            for (ApplicationSpace s : data.getApplicationSpaces()) {
                adds.put(s.getID(), 0L);
                s.getPartitioners().keySet().forEach(n -> revisions(partitionerRevisions, s.getID()).put(n, 1L));
                s.getChannelExtractors().keySet().forEach(n -> revisions(extractorRevisions, s.getID()).put(n, 1L));
                s.getEventCharacterisers().keySet().forEach(n -> revisions(characteriserRevisions, s.getID()).put(n, 1L));
            }
        } catch (RuntimeException e) {
            if (writerLock != null) {
                writerLock.close(); // refused to start: the store is free for the next one
            }
            throw e;
        }
    }

    /**
     * Takes the OS lock {@code <ModuleLocationWriter>.lock} for this process's life (released by
     * the kernel if it dies), or refuses to start naming the process that holds it.
     */
    private static macs.ofai.tools.ProcessLock lockWriterLocation(ParameterProvider p, Path w) {
        Path file = w.resolveSibling(w.getFileName() + ".lock");
        try {
            return macs.ofai.tools.ProcessLock.tryTake(file).orElseThrow(() -> p.error(LOCATION_WRITER.name(), w
                    + " is being written by another ApplicationSpacesModule (process "
                    + macs.ofai.tools.ProcessLock.holder(file) + " holds " + file + "): one writer per store; stop that"
                    + " one first, or give this module another " + LOCATION_WRITER.name()));
        } catch (IOException e) {
            throw p.error(LOCATION_WRITER.name(), "cannot take the writer's lock " + file + ": " + e.getMessage(), e);
        }
    }

    private static boolean samePlace(Path a, Path b) {
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    /**
     * Whether the writer location holds data that the first write would replace; refuses to start
     * where it does and ExistingWriterLocation is {@code refuse}.
     */
    private boolean existingData(ParameterProvider p) {
        boolean holds = holdsData(p);
        if (holds && existingWriterLocation.equals("refuse")) {
            String what = ID.isGiven(p) ? "this new, empty module '" + ID.get(p) + "'"
                    : "the module read from " + LOCATION_READER.get(p);
            throw p.error(LOCATION_WRITER.name(), writerLocation + " already holds stored data (an"
                    + " ApplicationSpacesModule), which " + what + " would replace: refusing to start. To continue"
                    + " that module, read it (ModuleLocationReader = the same folder, as"
                    + " config/ApplicationSpacesModuleLearned.xml does, or set " + EXISTING_WRITER_LOCATION.name()
                    + " to resume); to keep it and start anew, set parameter "
                    + EXISTING_WRITER_LOCATION.name() + " to backup (it is renamed to " + writerLocation
                    + ".backup-<date>) or move it away; to delete it, set " + EXISTING_WRITER_LOCATION.name()
                    + " to replace");
        }
        return holds;
    }

    /** Whether the writer location holds stored data. */
    private boolean holdsData(ParameterProvider p) {
        if (writer == null) {
            return false;
        }
        try {
            return writer.holdsData(writerLocation);
        } catch (IOException e) {
            throw p.error(LOCATION_WRITER.name(), "cannot examine " + writerLocation + ": " + e.getMessage(), e);
        }
    }

    /**
     * Makes the writer location ready for the first write that could replace its content: applies
     * ExistingWriterLocation's {@code backup} (once). Called with the store lock or the
     * initialisation monitor held.
     */
    private void prepareWriterLocation() throws IOException {
        if (writerLocationReady) {
            return;
        }
        if (existingWriterLocation.equals("backup") && writer.holdsData(writerLocation)) {
            String backup = writer.keepAsBackup(writerLocation);
            LOG.info("ApplicationSpacesModule {}: kept what {} held as {} ({} backup)", data.getID(), writerLocation,
                    backup, EXISTING_WRITER_LOCATION.name());
        }
        writerLocationReady = true;
    }

    /** "2 ApplicationSpaces, 40 TrajectorySets", for the log. */
    private static String summary(macs.ofai.learning.data.ApplicationSpacesModule m) {
        int sets = 0;
        for (ApplicationSpace s : m.getApplicationSpaces()) {
            sets += s.size();
        }
        return m.getApplicationSpaces().size() + " ApplicationSpaces, " + sets + " TrajectorySets";
    }

    private static macs.ofai.learning.data.ApplicationSpacesModule read(ParameterProvider p, Parameter<Path> location,
            Parameter<String> medium, Parameter<String> pkg) {
        ApplicationSpacesModuleReader reader;
        try {
            reader = ApplicationSpacesModuleReaderFactory.getReader(medium.get(p), pkg.get(p));
        } catch (IOException e) {
            throw p.error(medium.name(), e.getMessage(), e);
        }
        Path where = location.get(p);
        try {
            return reader.read(where.toString());
        } catch (IOException e) {
            throw p.error(location.name(), "cannot read the ApplicationSpacesModule at " + where + ": " + e.getMessage(), e);
        }
    }

    /** Copies the module whole to the writer location and marks it newer (once; adds wait for it). */
    private void initialiseWriter() throws IOException {
        if (writerInitialised) {
            return;
        }
        synchronized (initialising) {
            if (!writerInitialised) {
                prepareWriterLocation();
                writeModule();
                createMarker();
                writerInitialised = true;
            }
        }
    }

    /** Writes the whole module to the writer location (mutations wait meanwhile). */
    private void writeModule() throws IOException {
        lock.readLock().lock();
        try {
            writer.write(data, writerLocation);
        } finally {
            lock.readLock().unlock();
        }
    }

    private void createMarker() throws IOException {
        if (!Files.exists(marker)) {
            Files.writeString(marker, "ApplicationSpacesModule " + data.getID()
                    + ": this copy is newer than the reader location until the module is stopped\n");
            try (FileChannel c = FileChannel.open(marker, StandardOpenOption.WRITE)) {
                c.force(true);
            }
            try (FileChannel d = FileChannel.open(marker.toAbsolutePath().getParent(), StandardOpenOption.READ)) {
                d.force(true);
            } catch (IOException e) {
                // a folder that cannot be opened for force: the marker is as durable as the file system makes it
            }
        }
    }

    private static Map<String, Long> revisions(Map<String, Map<String, Long>> all, String space) {
        return all.computeIfAbsent(space, k -> new TreeMap<>());
    }

    @Override
    public String getID() {
        return data.getID();
    }

    private void requireOpen() {
        if (closed) {
            throw new IllegalStateException("ApplicationSpacesModule " + data.getID() + " is stopped");
        }
    }

    private static void requireID(String spaceID) {
        if (spaceID == null || spaceID.isBlank()) {
            throw new IllegalArgumentException("an ApplicationSpace ID must not be blank");
        }
    }

    @Override
    public void addTrajectorySet(String applicationSpaceID, TrajectorySet set) throws RemoteException {
        requireID(applicationSpaceID);
        if (set == null) {
            throw new IllegalArgumentException("no TrajectorySet given for ApplicationSpace '" + applicationSpaceID + "'");
        }
        storeLock.readLock().lock();
        try {
            requireOpen();
            // IDs that differ only in case share a lock: of two such adds, the second sees the first
            ReentrantLock same = sameSet[Math.floorMod(Identifiers.foldKey(applicationSpaceID).hashCode() * 31
                    + Identifiers.foldKey(set.getID()).hashCode(), sameSet.length)];
            same.lock();
            try {
                // refused before anything is written: a refused add leaves no trace
                boolean newSpace = !addable(applicationSpaceID, set);
                if (newSpace) {
                    newSpaces.lock(); // spaces whose IDs differ only in case: one at a time
                }
                try {
                    if (newSpace) {
                        addable(applicationSpaceID, set);
                    }
                    store(applicationSpaceID, set);
                } finally {
                    if (newSpace) {
                        newSpaces.unlock();
                    }
                }
            } finally {
                same.unlock();
            }
        } finally {
            storeLock.readLock().unlock();
        }
    }

    /** Whether the space exists; refuses (changing nothing) a set that the space would refuse. */
    private boolean addable(String spaceID, TrajectorySet set) {
        lock.writeLock().lock();
        try {
            return data.requireAddable(spaceID, set);
        } finally {
            lock.writeLock().unlock();
        }
    }

    /** Writes the set (durable adds) and then holds it; a set not held is not left stored. */
    private void store(String spaceID, TrajectorySet set) throws RemoteException {
        boolean written = false;
        boolean replacing = false;
        if (writer != null && persistEach) {
            lock.readLock().lock();
            try {
                ApplicationSpace s = data.getApplicationSpace(spaceID);
                replacing = s != null && s.getTrajectorySet(set.getID()) != null;
            } finally {
                lock.readLock().unlock();
            }
            try {
                initialiseWriter();
                writer.writeTrajectorySet(spaceID, set, writerLocation);
                written = true;
            } catch (IOException e) {
                throw new macs.ofai.learning.modules.rmi.NotStoredException("ApplicationSpacesModule " + data.getID()
                        + ": TrajectorySet '" + set.getID() + "' of '" + spaceID + "' could not be stored (not added): "
                        + e.getMessage(), e);
            }
        }
        RuntimeException refused = null;
        lock.writeLock().lock();
        try {
            data.getOrCreateApplicationSpace(spaceID).addTrajectorySet(set);
            adds.merge(spaceID, 1L, Long::sum);
            long r = spaceRevisions.merge(spaceID, 1L, Long::sum);
            setRevisions.computeIfAbsent(spaceID, k -> new HashMap<>()).put(set.getID(), r);
        } catch (RuntimeException e) {
            refused = e;
        } finally {
            lock.writeLock().unlock();
        }
        if (refused != null) {
            if (written && !replacing) {
                // checked before the write, so not expected; but what is not held must not stay stored
                try {
                    writer.removeTrajectorySet(spaceID, set.getID(), writerLocation);
                } catch (IOException r) {
                    refused.addSuppressed(r);
                }
            }
            throw refused;
        }
    }

    @Override
    public Set<String> getApplicationSpaceIDs() {
        lock.readLock().lock();
        try {
            return new TreeSet<>(data.getApplicationSpaceIDs());
        } finally {
            lock.readLock().unlock();
        }
    }

    /**
     * A copy of the space: its own maps, the same (never changed) TrajectorySets and derived
     * objects, so that RMI serialises it outside the lock while adds go on.
     */
    @Override
    public ApplicationSpace getApplicationSpace(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            if (s != null) {
                wholeCopies.incrementAndGet();
            }
            return s == null ? null : copy(s);
        } finally {
            lock.readLock().unlock();
        }
    }

    /**
     * How many whole copies of a space this module has handed out ({@link #getApplicationSpace}):
     * the learning modules ask for what changed instead (DESIGN 9), so that a learning round ships
     * no whole space.
     */
    public long wholeCopies() {
        return wholeCopies.get();
    }

    @Override
    public long getRevision(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            return data.getApplicationSpace(applicationSpaceID) == null ? -1
                    : spaceRevisions.getOrDefault(applicationSpaceID, 0L);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public macs.ofai.learning.modules.rmi.SetsSince getTrajectorySetsSince(String applicationSpaceID, long revision) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            if (s == null) {
                return null;
            }
            Map<String, Long> at = setRevisions.getOrDefault(applicationSpaceID, Map.of());
            List<TrajectorySet> sets = new ArrayList<>();
            for (String id : new TreeSet<>(s.getTrajectorySetIDs())) {
                if (revision < 0 || at.getOrDefault(id, 0L) > revision) {
                    sets.add(s.getTrajectorySet(id));
                }
            }
            return new macs.ofai.learning.modules.rmi.SetsSince(applicationSpaceID, epoch,
                    spaceRevisions.getOrDefault(applicationSpaceID, 0L), sets, new TreeSet<>(s.getTrajectorySetIDs()));
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public macs.ofai.learning.modules.rmi.DerivedObjects getDerivedObjects(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : macs.ofai.learning.modules.rmi.DerivedObjects.of(s,
                    spaceRevisions.getOrDefault(applicationSpaceID, 0L));
        } finally {
            lock.readLock().unlock();
        }
    }

    private static ApplicationSpace copy(ApplicationSpace s) {
        ApplicationSpace c = new ApplicationSpace(s.getID());
        s.getTrajectorySets().forEach(c::addTrajectorySet);
        s.getPartitioners().forEach(c::addPartitioner);
        s.getChannelExtractors().forEach(c::addChannelExtractor);
        s.getEventCharacterisers().forEach(c::addEventCharacteriser);
        return c;
    }

    @Override
    public int getNumberOfTrajectorySets(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? 0 : s.size();
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public Set<String> getTrajectorySetIDs(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? Set.of() : new TreeSet<>(s.getTrajectorySetIDs());
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public TrajectorySet getTrajectorySet(String applicationSpaceID, String trajectorySetID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getTrajectorySet(trajectorySetID);
        } finally {
            lock.readLock().unlock();
        }
    }

    private interface Store {
        void into(ApplicationSpace s);
    }

    private void addDerived(String spaceID, String name, Object object, String kind, Store store,
            Map<String, Map<String, Long>> revisions) throws RemoteException {
        requireID(spaceID);
        if (name == null || name.isBlank() || object == null) {
            throw new IllegalArgumentException("a " + kind + " needs a name and an object");
        }
        storeLock.writeLock().lock();
        try {
            requireOpen();
            ApplicationSpace s;
            ApplicationSpace updated;
            lock.readLock().lock();
            try {
                s = data.getApplicationSpace(spaceID);
                if (s == null) {
                    throw new IllegalArgumentException("ApplicationSpacesModule " + data.getID()
                            + " has no ApplicationSpace '" + spaceID + "'");
                }
                updated = copy(s);
            } finally {
                lock.readLock().unlock();
            }
            store.into(updated);
            if (writer != null && persistEach) {
                try {
                    initialiseWriter();
                    writer.writeApplicationSpace(updated, writerLocation);
                } catch (IOException e) {
                    throw new RemoteException("ApplicationSpacesModule " + data.getID() + ": " + kind + " '" + name
                            + "' of '" + spaceID + "' could not be stored (not added): " + e.getMessage(), e);
                }
            }
            lock.writeLock().lock();
            try {
                store.into(s);
                revisions(revisions, spaceID).merge(name, 1L, Long::sum);
                spaceRevisions.merge(spaceID, 1L, Long::sum);
                storedAt.put(kind + "/" + spaceID + "/" + name, Instant.now());
            } finally {
                lock.writeLock().unlock();
            }
        } finally {
            storeLock.writeLock().unlock();
        }
    }

    @Override
    public void addPartitioner(String applicationSpaceID, String name, Partitioner partitioner) throws RemoteException {
        addDerived(applicationSpaceID, name, partitioner, "Partitioner", s -> s.addPartitioner(name, partitioner),
                partitionerRevisions);
    }

    @Override
    public void addChannelExtractor(String applicationSpaceID, String name, ChannelExtractor extractor)
            throws RemoteException {
        addDerived(applicationSpaceID, name, extractor, "ChannelExtractor", s -> s.addChannelExtractor(name, extractor),
                extractorRevisions);
    }

    @Override
    public void addEventCharacteriser(String applicationSpaceID, String name, EventCharacteriser characteriser)
            throws RemoteException {
        addDerived(applicationSpaceID, name, characteriser, "EventCharacteriser",
                s -> s.addEventCharacteriser(name, characteriser), characteriserRevisions);
    }

    @Override
    public Partitioner getPartitioner(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getPartitioner(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public ChannelExtractor getChannelExtractor(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getChannelExtractor(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public EventCharacteriser getEventCharacteriser(String applicationSpaceID, String name) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            return s == null ? null : s.getEventCharacteriser(name);
        } finally {
            lock.readLock().unlock();
        }
    }

    @Override
    public ApplicationSpaceStatus getStatus(String applicationSpaceID) {
        lock.readLock().lock();
        try {
            ApplicationSpace s = data.getApplicationSpace(applicationSpaceID);
            if (s == null) {
                return null;
            }
            return new ApplicationSpaceStatus(s.getID(), s.size(), adds.getOrDefault(s.getID(), 0L),
                    new TreeSet<>(s.getTrajectorySetIDs()), revisions(partitionerRevisions, s.getID()),
                    revisions(extractorRevisions, s.getID()), revisions(characteriserRevisions, s.getID()),
                    learned(s));
        } finally {
            lock.readLock().unlock();
        }
    }

    /** What the space's derived objects learned, and when (under the read lock). */
    private List<ApplicationSpaceStatus.Learned> learned(ApplicationSpace s) {
        List<ApplicationSpaceStatus.Learned> out = new ArrayList<>();
        s.getPartitioners().forEach((name, p) -> {
            Instant when = storedAt.get("Partitioner/" + s.getID() + "/" + name);
            int sets = -1;
            if (p instanceof GraphPartitioner g && g.getProvenance() != null) {
                when = when != null ? when : g.getProvenance().created();
                sets = g.getProvenance().trajectorySets();
            }
            out.add(new ApplicationSpaceStatus.Learned(ApplicationSpaceStatus.Kind.PARTITIONER, name,
                    revisions(partitionerRevisions, s.getID()).getOrDefault(name, 0L), when, p.getClass().getName(),
                    p.getNumberOfPartitions(), Set.of(), null, sets));
        });
        s.getChannelExtractors().forEach((name, e) -> {
            Set<String> channels = new TreeSet<>();
            for (int k = 0; k < e.getNumberOfPartitions(); k++) {
                channels.addAll(e.getRelevantChannels(k));
            }
            out.add(new ApplicationSpaceStatus.Learned(ApplicationSpaceStatus.Kind.CHANNEL_EXTRACTOR, name,
                    revisions(extractorRevisions, s.getID()).getOrDefault(name, 0L),
                    storedAt.get("ChannelExtractor/" + s.getID() + "/" + name), e.getClass().getName(),
                    e.getNumberOfPartitions(), channels, null, -1));
        });
        s.getEventCharacterisers().forEach((name, c) -> {
            Double accuracy = c instanceof NeuralNetworkEventCharacteriser n && n.isCharacterised()
                    && n.getTestAccuracy().isPresent() ? n.getTestAccuracy().getAsDouble() : null;
            int partitions = c.isCharacterised() ? c.getProvenance().numberOfPartitions() : 0;
            out.add(new ApplicationSpaceStatus.Learned(ApplicationSpaceStatus.Kind.EVENT_CHARACTERISER, name,
                    revisions(characteriserRevisions, s.getID()).getOrDefault(name, 0L),
                    storedAt.get("EventCharacteriser/" + s.getID() + "/" + name), c.getClass().getName(), partitions,
                    c.getCharacterisedChannels(), accuracy, -1));
        });
        return out;
    }

    @Override
    public void save() throws RemoteException {
        if (writer == null) {
            throw new IllegalStateException("ApplicationSpacesModule " + data.getID()
                    + " was configured without ModuleLocationWriter: nothing to save to");
        }
        storeLock.writeLock().lock();
        try {
            synchronized (initialising) {
                prepareWriterLocation();
            }
            writeModule();
            writerInitialised = true;
        } catch (IOException e) {
            throw new RemoteException("ApplicationSpacesModule " + data.getID() + ": saving to " + writerLocation
                    + " failed: " + e.getMessage(), e);
        } finally {
            storeLock.writeLock().unlock();
        }
    }

    /** The stored module itself (for tests and in-process use; not a copy). */
    public macs.ofai.learning.data.ApplicationSpacesModule getApplicationSpacesModule() {
        return data;
    }

    /**
     * Writes the module to ModuleLocationWriter (where one is configured) and stops taking adds.
     *
     * @throws IOException if saving failed (the module stays open so that it can be retried)
     */
    public void stopModule() throws IOException {
        if (writer != null) {
            storeLock.writeLock().lock();
            try {
                save();
                closed = true;
                // the writer location now holds exactly the module: no longer newer than the reader's
                Files.deleteIfExists(marker);
            } finally {
                storeLock.writeLock().unlock();
            }
        }
        close();
    }

    /** Stops taking adds without saving. */
    @Override
    public void close() {
        storeLock.writeLock().lock();
        try {
            closed = true;
            if (writerLock != null) {
                writerLock.close();
            }
        } finally {
            storeLock.writeLock().unlock();
        }
    }
}
