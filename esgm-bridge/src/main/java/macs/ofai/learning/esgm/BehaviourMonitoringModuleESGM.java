package macs.ofai.learning.esgm;

import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.LinkedBlockingDeque;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

import org.omg.CORBA.ORB;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StampedFrame;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;
import macs.ofai.learning.esgm.iiop.IiopTransport;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.BehaviourMonitoringModule;
import macs.ofai.tools.ModuleParameters;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.ParameterSchema.Kind;

/**
 * The BehaviourMonitoringModule of spec 3.1/4.1 for an ESGM: it pulls the ESGM's streams at a fixed
 * rate, converts their frames ({@link DataStructureConverter}), detects the begin and end of every
 * behaviour application from the behaviour-state stream, records the pre-, during- and
 * post-application phases ({@link ApplicationRecorder}) and stores each TrajectorySet, one
 * GenericTrajectory per stream, into the ApplicationSpace of its behaviour through the
 * ApplicationSpacesModule's RMI interface.
 *
 * <p>Started by ModuleManager from {@code config/BehaviourMonitoringModuleESGM.xml}. Parameters
 * (all optional; times in milliseconds):
 * <ul>
 * <li>{@code ESGM}: corbaloc, corbaname or IOR URL of the ESGM (default
 *     {@code corbaloc::127.0.0.1:20570/ESGM}); or instead {@code NamingService} (corbaloc URL of a
 *     naming service) and {@code ESGMName} (the name there, default "ESGM");</li>
 * <li>{@code ApplicationSpacesModuleInterface}: {@code //host[:port]/ID} of the
 *     ApplicationSpacesModule (default //127.0.0.1/ApplicationSpacesModule);</li>
 * <li>{@code BehaviourStateStream} (default "behaviour state"), {@code Streams} (comma-separated
 *     stream names to record, or ALL, the default), {@code StartAt} (OLDEST, the default:
 *     everything the ESGM still holds, so that nothing is missed when the module starts late or
 *     again; LATEST: what arrives from now on);</li>
 * <li>{@code PullInterval} (50), {@code PreApplicationLength} (1000), {@code PostApplicationLength}
 *     (1000), {@code MaximumApplicationLength} (60000), {@code ChannelGrace} (2000),
 *     {@code MaximumFramesPerPull} (1000);</li>
 * <li>{@code ConnectTimeout} (2000) and {@code ReplyTimeout} (2000) bound every CORBA call;
 *     {@code ReconnectDelay} (100) doubling up to {@code MaximumReconnectDelay} (5000) is the
 *     back-off after a failure, for the ESGM and the ApplicationSpacesModule alike;</li>
 * <li>{@code StartMonitoring} (true).</li>
 * </ul>
 * An unknown parameter is an error that names it ({@link #PARAMETERS}).
 *
 * <p>Bad input never stops the module: a frame that cannot be converted, of another entity than
 * its stream carries, or stamped out of order is skipped with a warning naming the stream, the
 * position and the frame; an ESGM that is gone or does not answer is retried with back-off and
 * pulling resumes at the position where it stopped, so no frame the ESGM still holds is missed
 * (TrajectorySet IDs come from the begin stamp, so recording the same application again, after a
 * restart with StartAt OLDEST, replaces the set instead of doubling it); a
 * TrajectorySet is retried until the ApplicationSpacesModule acknowledges it (and counted in
 * {@link #getNumberOfInvocations()} only then). Warnings go to the SLF4J logger of this class and
 * to {@link #getWarnings()}.
 */
public class BehaviourMonitoringModuleESGM implements BehaviourMonitoringModule, AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(BehaviourMonitoringModuleESGM.class);
    private static final int WARNINGS_KEPT = 1000;
    private static final long STREAM_REFRESH_MILLIS = 1000;
    private static final int CATCH_UP_PULLS = 20;

    /** The parameters this module accepts (ModuleManager -r checks config files against it). */
    public static final ParameterSchema PARAMETERS = new ParameterSchema()
            .optional("ESGM", Kind.STRING, "corbaloc:, corbaname: or IOR: URL of the ESGM "
                    + "(default corbaloc::127.0.0.1:20570/ESGM)")
            .optional("NamingService", Kind.STRING, "corbaloc URL of a naming service holding the ESGM, instead of ESGM")
            .optional("ESGMName", Kind.STRING, "the ESGM's name in NamingService (default ESGM)")
            .optional("ApplicationSpacesModuleInterface", Kind.MODULE_URL,
                    "//host[:port]/ID of the ApplicationSpacesModule (default //127.0.0.1/ApplicationSpacesModule)")
            .optional("BehaviourStateStream", Kind.STRING, "the stream of BehaviourState frames (default behaviour state)")
            .optional("Streams", Kind.STRING, "comma-separated streams to record, or ALL (default)")
            .choice("StartAt", false, "OLDEST (default): all the ESGM holds; LATEST: frames from now on",
                    "OLDEST", "LATEST")
            .optional("PullInterval", Kind.POSITIVE_INT, "ms between pulls (default 50)")
            .optional("PreApplicationLength", Kind.LONG, "ms recorded before each application (default 1000)")
            .optional("PostApplicationLength", Kind.LONG, "ms recorded after each application (default 1000)")
            .optional("MaximumApplicationLength", Kind.POSITIVE_INT, "longest application kept, ms (default 60000)")
            .optional("ChannelGrace", Kind.LONG, "ms to wait for lagging streams (default 2000)")
            .optional("MaximumFramesPerPull", Kind.POSITIVE_INT, "frames asked for per pull (default 1000)")
            .optional("ConnectTimeout", Kind.POSITIVE_INT, "ms a CORBA connect may take (default 2000)")
            .optional("ReplyTimeout", Kind.POSITIVE_INT, "ms a CORBA reply may take (default 2000)")
            .optional("ReconnectDelay", Kind.POSITIVE_INT, "first back-off after a failure, ms (default 100)")
            .optional("MaximumReconnectDelay", Kind.POSITIVE_INT, "longest back-off, ms (default 5000)")
            .optional("StoreTimeout", Kind.POSITIVE_INT, "ms an ApplicationSpacesModule may take to acknowledge a "
                    + "TrajectorySet before the store is retried (default 30000)")
            .optional("StartMonitoring", Kind.BOOLEAN, "whether to monitor from the start (default true)")
            .optional("PlainIiopOnNetwork", Kind.BOOLEAN, "true lets plain IIOP reach an ESGM (or naming service) that"
                    + " is not on loopback, for a closed lab network only, with a warning at start (default false: across"
                    + " hosts the ESGM is reached by a corbaloc:ssliop: URL over the deployment's TLS)")
            .rule(p -> {
                if (p.has("ESGM") && p.has("NamingService")) {
                    throw p.error("NamingService", "give either ESGM (a URL) or NamingService (with ESGMName), not both");
                }
                if (p.has("ESGMName") && !p.has("NamingService")) {
                    throw p.error("ESGMName", "needs NamingService");
                }
            });

    private final String id;
    private final String asmUrl;
    private final RmiEndpoints.ModuleURL asmLocation;
    private final String stateStream;
    private final Set<String> wantedStreams; // null = all
    private final boolean startAtOldest;
    private final long pullInterval;
    private final int maxFramesPerPull;
    private final long reconnectDelay;
    private final long maxReconnectDelay;
    private final long replyTimeout;
    private final long storeTimeout;
    /** Runs the RMI store calls, so that one that never returns is abandoned after StoreTimeout. */
    private final java.util.concurrent.ExecutorService storeCalls;

    private final DataStructureConverter converter = new DataStructureConverter();
    private final ApplicationRecorder recorder;
    private final ORB orb;
    private final EsgmConnection esgm;

    private final Map<String, Long> cursors = new LinkedHashMap<>();
    /** The streams pulled now; a stream the ESGM stops offering keeps its cursor for its return. */
    private final Set<String> active = new LinkedHashSet<>();
    private final Set<String> warnedMissing = new HashSet<>();
    private long lastStreamRefresh = Long.MIN_VALUE;
    private boolean disconnected;

    private final LinkedBlockingDeque<ApplicationRecorder.Recorded> toStore = new LinkedBlockingDeque<>();
    private final Deque<String> warnings = new ArrayDeque<>();
    private final AtomicLong stored = new AtomicLong();
    private final AtomicLong framesPulled = new AtomicLong();
    private final AtomicLong framesRejected = new AtomicLong();
    private volatile String lastError;
    private volatile boolean monitoring;
    private volatile boolean running = true;
    private volatile boolean resetRequested;
    private volatile ApplicationSpacesModuleInterface asm;
    private final Thread poller;
    private final Thread storer;

    /**
     * Reads the parameters, creates the CORBA client and starts monitoring (unless
     * {@code StartMonitoring} is false). Nothing is contacted yet: an ESGM or an
     * ApplicationSpacesModule that is not there is waited for.
     *
     * @throws ParameterException for an unknown, malformed or contradictory parameter
     */
    public BehaviourMonitoringModuleESGM(ParameterProvider p) {
        PARAMETERS.check(p);
        id = p.getModuleID() != null ? p.getModuleID() : "BehaviourMonitoringModule";
        asmUrl = p.getString("ApplicationSpacesModuleInterface", "//127.0.0.1/ApplicationSpacesModule");
        try {
            asmLocation = RmiEndpoints.ModuleURL.parse(asmUrl);
        } catch (IllegalArgumentException e) {
            throw p.error("ApplicationSpacesModuleInterface", e.getMessage(), e);
        }
        stateStream = nonBlank(p, "BehaviourStateStream", "behaviour state");
        String streams = p.getString("Streams", "ALL");
        if (streams.equalsIgnoreCase("ALL")) {
            wantedStreams = null;
        } else {
            Set<String> s = new LinkedHashSet<>();
            for (String n : streams.split(",")) {
                if (!n.isBlank()) {
                    s.add(n.strip());
                }
            }
            if (s.isEmpty()) {
                throw p.error("Streams", "names no stream (give ALL or a comma-separated list)");
            }
            s.add(stateStream);
            wantedStreams = s;
        }
        startAtOldest = !p.has("StartAt") || p.getChoice("StartAt", "OLDEST", "LATEST").equals("OLDEST");
        pullInterval = positive(p, "PullInterval", 50);
        long pre = nonNegative(p, "PreApplicationLength", 1000);
        long post = nonNegative(p, "PostApplicationLength", 1000);
        long max = positive(p, "MaximumApplicationLength", 60_000);
        long grace = nonNegative(p, "ChannelGrace", 2000);
        maxFramesPerPull = (int) Math.min(Integer.MAX_VALUE, positive(p, "MaximumFramesPerPull", 1000));
        long connectTimeout = positive(p, "ConnectTimeout", 2000);
        replyTimeout = positive(p, "ReplyTimeout", 2000);
        reconnectDelay = positive(p, "ReconnectDelay", 100);
        maxReconnectDelay = Math.max(reconnectDelay, positive(p, "MaximumReconnectDelay", 5000));
        storeTimeout = positive(p, "StoreTimeout", 30_000);
        boolean start = p.getBoolean("StartMonitoring", true);

        String esgmUrl = p.getString("ESGM", "corbaloc::127.0.0.1:20570/ESGM");
        if (!p.has("NamingService") && !(esgmUrl.startsWith("corbaloc:") || esgmUrl.startsWith("corbaname:")
                || esgmUrl.startsWith("IOR:"))) {
            throw p.error("ESGM", "'" + esgmUrl + "' is not a corbaloc:, corbaname: or IOR: URL");
        }
        boolean plainOnNetwork = p.getBoolean("PlainIiopOnNetwork", false);
        checkEsgmTransport(p, plainOnNetwork);
        recorder = new ApplicationRecorder(stateStream, pre, post, max, grace, this::warn);
        orb = EsgmOrbs.newClientOrb(connectTimeout, replyTimeout, plainOnNetwork);
        esgm = p.has("NamingService")
                ? EsgmConnection.inNamingService(orb, p.getString("NamingService"), nonBlank(p, "ESGMName", "ESGM"))
                : EsgmConnection.atUrl(orb, esgmUrl);
        monitoring = start;
        storeCalls = java.util.concurrent.Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, id + " store call");
            t.setDaemon(true);
            return t;
        });
        poller = new Thread(this::pollLoop, id + " ESGM poller");
        storer = new Thread(this::storeLoop, id + " TrajectorySet storer");
        poller.setDaemon(true);
        storer.setDaemon(true);
        poller.start();
        storer.start();
        LOG.info("{}: monitoring ESGM {} (behaviour state: '{}'), storing into {}", id, esgm.location(), stateStream,
                asmUrl);
    }

    /**
     * Refuses at start an ESGM location this module would not be allowed to reach (DESIGN.md sections
     * 9 and 10): a host that is not loopback over plain IIOP without {@code PlainIiopOnNetwork} (which
     * is warned about), or TLS ({@code ssliop}) in a JVM without the deployment's TLS settings.
     */
    private void checkEsgmTransport(ParameterProvider p, boolean plainOnNetwork) {
        String parameter = p.has("NamingService") ? "NamingService" : "ESGM";
        String url = p.getString(parameter, "corbaloc::127.0.0.1:20570/ESGM");
        for (IiopTransport.Endpoint e : IiopTransport.endpoints(url)) {
            if (e.tls() && DeploymentTls.installed().isEmpty()) {
                throw p.error(parameter, "'" + url + "' asks for TLS (ssliop), and this JVM has no TLS settings: give"
                        + " the module's config " + String.join(", ", ModuleParameters.TLS));
            }
            if (!e.tls() && !e.loopback()) {
                if (!plainOnNetwork) {
                    throw p.error(parameter, "'" + url + "' names " + e.host() + ", which is not a loopback address:"
                            + " across hosts the ESGM speaks IIOP over TLS (corbaloc:ssliop:" + e.host()
                            + ":<port>/<key>, with this JVM's TLS settings), or set PlainIiopOnNetwork to true on a"
                            + " closed lab network");
                }
                LOG.warn("{}: PlainIiopOnNetwork is true: the ESGM at {} is read over plain IIOP; anyone on that network"
                        + " can read or forge its frames. Use this on a closed lab network only.", id, e.host());
            }
        }
    }

    private static String nonBlank(ParameterProvider p, String name, String fallback) {
        String s = p.getString(name, fallback);
        if (s.isBlank()) {
            throw p.error(name, "must not be blank");
        }
        return s;
    }

    private static long positive(ParameterProvider p, String name, long fallback) {
        long v = p.getLong(name, fallback);
        if (v <= 0) {
            throw p.error(name, v + " is not > 0");
        }
        return v;
    }

    private static long nonNegative(ParameterProvider p, String name, long fallback) {
        long v = p.getLong(name, fallback);
        if (v < 0) {
            throw p.error(name, v + " is not >= 0");
        }
        return v;
    }

    // ------------------------------------------------------------------ pulling

    private void pollLoop() {
        long backoff = reconnectDelay;
        while (running) {
            long t0 = System.currentTimeMillis();
            if (resetRequested) {
                recorder.reset();
                resetRequested = false;
            }
            if (monitoring) {
                try {
                    pullOnce();
                    if (disconnected) {
                        LOG.info("{}: ESGM {} answers again; pulling resumes where it stopped", id, esgm.location());
                        disconnected = false;
                    }
                    backoff = reconnectDelay;
                } catch (EsgmUnavailableException e) {
                    warn(e.getMessage() + "; retrying in " + backoff + " ms");
                    disconnected = true;
                    sleep(backoff);
                    backoff = Math.min(backoff * 2, maxReconnectDelay);
                    continue;
                } catch (RuntimeException e) {
                    // A bug or a broken frame that slipped through: say so and go on pulling.
                    warn("pulling from ESGM " + esgm.location() + " failed unexpectedly: " + e);
                    LOG.debug("stack", e);
                }
                if (!resetRequested) {
                    for (ApplicationRecorder.Recorded r : recorder.poll(System.currentTimeMillis())) {
                        toStore.add(r);
                    }
                }
            }
            sleep(pullInterval - (System.currentTimeMillis() - t0));
        }
    }

    private void pullOnce() throws EsgmUnavailableException {
        long now = System.currentTimeMillis();
        if (active.isEmpty() || now - lastStreamRefresh >= STREAM_REFRESH_MILLIS || disconnected) {
            refreshStreams();
            lastStreamRefresh = now;
        }
        // The behaviour state first: the other streams then reach at least as far in time.
        if (active.contains(stateStream)) {
            pullStream(stateStream);
        }
        for (String s : new ArrayList<>(active)) {
            if (!s.equals(stateStream)) {
                pullStream(s);
            }
        }
    }

    private void refreshStreams() throws EsgmUnavailableException {
        StreamInfo[] offered = esgm.listStreams();
        Set<String> names = new LinkedHashSet<>();
        for (StreamInfo i : offered) {
            names.add(i.name);
            boolean wanted = wantedStreams == null || wantedStreams.contains(i.name);
            if (wanted && !cursors.containsKey(i.name)) {
                cursors.put(i.name, startAtOldest ? 0L : i.next);
            }
            if (wanted && active.add(i.name)) {
                LOG.info("{}: recording stream '{}' ({}) from position {}", id, i.name, i.entity,
                        cursors.get(i.name));
            }
        }
        List<String> missing = new ArrayList<>();
        if (wantedStreams != null) {
            for (String w : wantedStreams) {
                if (!names.contains(w)) {
                    missing.add(w);
                }
            }
        } else if (!names.contains(stateStream)) {
            missing.add(stateStream);
        }
        for (String m : missing) {
            if (warnedMissing.add(m)) {
                warn("stream '" + m + "' is not offered by ESGM " + esgm.location() + " (offered: "
                        + String.join(", ", names) + ")" + (m.equals(stateStream)
                                ? "; without the behaviour state no application can be detected" : ""));
            }
        }
        warnedMissing.retainAll(missing);
    }

    private void pullStream(String stream) throws EsgmUnavailableException {
        for (int round = 0; round < CATCH_UP_PULLS; round++) {
            long from = cursors.get(stream);
            PullResult r;
            try {
                r = esgm.pull(stream, from, maxFramesPerPull);
            } catch (UnknownStream e) {
                warn("stream '" + stream + "' is no longer offered by ESGM " + esgm.location() + ": " + e.name
                        + "; its position " + from + " is kept for its return");
                active.remove(stream);
                return;
            }
            if (r.first_held > from) {
                warn("stream '" + stream + "': positions " + from + ".." + (r.first_held - 1)
                        + " are no longer held by ESGM " + esgm.location() + " (pulled too late); they are lost");
            }
            long expected = Math.max(from, r.first_held);
            for (StampedFrame f : r.frames) {
                if (f.position != expected) {
                    warn("stream '" + stream + "': frame at position " + f.position + " where " + expected
                            + " was due; positions in between are lost");
                }
                expected = f.position + 1;
                framesPulled.incrementAndGet();
                accept(stream, f);
            }
            cursors.put(stream, Math.max(r.next, expected));
            if (r.frames.length < maxFramesPerPull) {
                return;
            }
        }
    }

    /** Converts one frame and hands it to the recorder, or skips it with a warning. */
    private void accept(String stream, StampedFrame f) {
        String where = "stream '" + stream + "' position " + f.position + " (stamp " + f.stamp + ")";
        Object value;
        try {
            value = converter.toValue(f.frame);
        } catch (FrameConversionException e) {
            reject(where + ": " + e.getMessage() + "; frame skipped");
            return;
        }
        Object stored = DataStructureConverter.toStored(value);
        Class<?> type = recorder.typeOf(stream);
        if (type != null && type != stored.getClass()) {
            reject(where + ": frame '" + f.frame.name + "' in a stream of " + type.getSimpleName()
                    + " frames; frame skipped");
            return;
        }
        long latest = recorder.latest(stream);
        if (latest != Long.MIN_VALUE && f.stamp <= latest) {
            reject(where + ": stamp " + f.stamp + (f.stamp == latest ? " repeats" : " falls behind")
                    + " the previous stamp " + latest + " (out of order); frame skipped");
            return;
        }
        if (stream.equals(stateStream)) {
            if (!(value instanceof BehaviourState s)) {
                reject(where + ": frame '" + f.frame.name + "' in the behaviour-state stream, which needs "
                        + "BehaviourState frames; frame skipped");
                return;
            }
            recorder.addState(f.stamp, s);
        } else {
            recorder.add(stream, f.stamp, stored);
        }
    }

    private void reject(String message) {
        framesRejected.incrementAndGet();
        warn(message);
    }

    // ------------------------------------------------------------------ storing

    private void storeLoop() {
        long backoff = reconnectDelay;
        while (running || !toStore.isEmpty()) {
            ApplicationRecorder.Recorded r;
            try {
                r = toStore.poll(100, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                // close(), or stopModule() after its grace: what is left stays in toStore
                return;
            }
            if (r == null) {
                continue;
            }
            try {
                ApplicationSpacesModuleInterface a = asm;
                if (a == null) {
                    a = asmLocation.lookup(ApplicationSpacesModuleInterface.class);
                    asm = a;
                }
                store(a, r);
                stored.incrementAndGet();
                backoff = reconnectDelay;
                LOG.info("{}: stored TrajectorySet {} into ApplicationSpace '{}'", id, r.set().getID(), r.behaviour());
            } catch (InterruptedException e) {
                // stopped while a store call was under way: the set stays to be stored
                toStore.addFirst(r);
                return;
            } catch (RemoteException | NotBoundException | RuntimeException e) {
                asm = null;
                toStore.addFirst(r);
                if (!running) {
                    return;
                }
                warn("TrajectorySet " + r.set().getID() + " of '" + r.behaviour() + "' could not be stored into "
                        + asmUrl + " (" + e + "); retrying in " + backoff + " ms");
                sleep(backoff);
                backoff = Math.min(backoff * 2, maxReconnectDelay);
            }
        }
    }

    /**
     * One RMI store call, bounded by StoreTimeout. A call that times out is abandoned (its thread
     * may still be blocked in the transport) and the set is stored again later; set IDs are the
     * application's begin stamp, so a late acknowledgement of the abandoned call only replaces the
     * set with itself.
     */
    private void store(ApplicationSpacesModuleInterface a, ApplicationRecorder.Recorded r)
            throws RemoteException, InterruptedException {
        java.util.concurrent.Future<?> call = storeCalls.submit(() -> {
            a.addTrajectorySet(r.behaviour(), r.set());
            return null;
        });
        try {
            call.get(storeTimeout, TimeUnit.MILLISECONDS);
        } catch (java.util.concurrent.TimeoutException e) {
            call.cancel(true);
            throw new RemoteException("no acknowledgement within " + storeTimeout + " ms (StoreTimeout)");
        } catch (java.util.concurrent.ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RemoteException re) {
                throw re;
            }
            if (c instanceof RuntimeException re) {
                throw re;
            }
            throw new RemoteException(String.valueOf(c), c);
        }
    }

    // ------------------------------------------------------------------ remote interface

    @Override
    public String getID() {
        return id;
    }

    @Override
    public boolean isRunning() {
        return running;
    }

    /** The number of TrajectorySets the ApplicationSpacesModule acknowledged. */
    @Override
    public long getNumberOfInvocations() {
        return stored.get();
    }

    @Override
    public String getLastError() {
        return lastError;
    }

    @Override
    public void startMonitoring() {
        monitoring = true;
    }

    /** Stops monitoring; applications being recorded are dropped (the next start begins afresh). */
    @Override
    public void stopMonitoring() {
        monitoring = false;
        resetRequested = true;
    }

    @Override
    public boolean isMonitoring() {
        return monitoring;
    }

    /**
     * Stops pulling, gives the TrajectorySets already recorded a bounded time to be stored
     * ({@code 2 x ReplyTimeout} plus a second), and closes the CORBA client. Sets still not
     * acknowledged then are named in an error. Returns within about {@code 3 x ReplyTimeout + 3} s.
     */
    public void stopModule() {
        shutdown(true);
    }

    /**
     * Releases the module without storing what is still waiting (ModuleManager's create test):
     * threads and CORBA client stop at once.
     */
    @Override
    public void close() {
        shutdown(false);
    }

    private synchronized void shutdown(boolean flush) {
        if (!running && !poller.isAlive() && !storer.isAlive()) {
            return;
        }
        monitoring = false;
        running = false;
        poller.interrupt();
        join(poller, replyTimeout + 1000);
        if (flush && !poller.isAlive()) {
            List<String> pending = recorder.describePending();
            if (!pending.isEmpty()) {
                warn("stopped while recording: applications " + pending + " are not complete and not stored");
            }
        }
        if (flush) {
            join(storer, 2 * replyTimeout + 1000);
        }
        if (storer.isAlive()) {
            storer.interrupt();
            join(storer, replyTimeout + 1000);
        }
        if (flush && !toStore.isEmpty()) {
            List<String> ids = new ArrayList<>();
            toStore.forEach(r -> ids.add(r.behaviour() + "/" + r.set().getID()));
            String m = id + ": stopped with " + ids.size() + " TrajectorySets not acknowledged by " + asmUrl
                    + ", not stored: " + ids;
            lastError = m;
            LOG.error(m);
        }
        storeCalls.shutdownNow();
        try {
            orb.shutdown(false);
            orb.destroy();
        } catch (RuntimeException e) {
            LOG.debug("ORB shutdown", e);
        }
    }

    // ------------------------------------------------------------------ local observation

    /** The most recent warnings (at most 1000), oldest first. */
    public List<String> getWarnings() {
        synchronized (warnings) {
            return List.copyOf(warnings);
        }
    }

    /** Frames pulled from the ESGM so far. */
    public long getFramesPulled() {
        return framesPulled.get();
    }

    /** Frames skipped as bad so far. */
    public long getFramesRejected() {
        return framesRejected.get();
    }

    /** TrajectorySets recorded and waiting for the ApplicationSpacesModule's acknowledgement. */
    public int getNumberOfUnstoredSets() {
        return toStore.size();
    }

    private void warn(String message) {
        String m = id + ": " + message;
        LOG.warn(m);
        lastError = m;
        synchronized (warnings) {
            warnings.addLast(m);
            while (warnings.size() > WARNINGS_KEPT) {
                warnings.removeFirst();
            }
        }
    }

    private static void sleep(long millis) {
        if (millis <= 0) {
            return;
        }
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            // stopModule: the loop checks running
        }
    }

    private static void join(Thread t, long millis) {
        try {
            t.join(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
