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
import java.util.concurrent.Executors;
import java.util.concurrent.LinkedBlockingDeque;
import java.util.concurrent.ScheduledExecutorService;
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
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterType;
import macs.ofai.tools.ModuleParameters;
import macs.ofai.tools.OutageReport;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The BehaviourMonitoringModule of spec 3.1/4.1 for an ESGM: it pulls the ESGM's streams at a fixed
 * rate, converts their frames ({@link DataStructureConverter}), detects the begin and end of every
 * behaviour application from the behaviour-state stream, records the pre-, during- and
 * post-application phases ({@link ApplicationRecorder}) and stores each TrajectorySet, one
 * GenericTrajectory per stream, into the ApplicationSpace of its behaviour through the
 * ApplicationSpacesModule's RMI interface.
 *
 * <p>Started by ModuleManager from {@code config/BehaviourMonitoringModuleESGM.xml}. Its parameters
 * are declared below, each with its default and range (all optional, times in milliseconds); the
 * table in esgm-bridge/README.md is generated from them.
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

    /** {@code ESGM}: the ESGM's URL. */
    public static final Parameter<String> ESGM = Parameter.of("ESGM", ParameterType.of(
            "corbaloc:, corbaname: or IOR: URL", (u, n, source) -> {
                if (u.startsWith("corbaloc:") || u.startsWith("corbaname:") || u.startsWith("IOR:")) {
                    return u;
                }
                throw source.error(n, "'" + u + "' is not a corbaloc:, corbaname: or IOR: URL");
            })).withDefault("corbaloc::127.0.0.1:20570/ESGM").description("URL of the ESGM");
    /** {@code NamingService}: a naming service holding the ESGM, instead of ESGM. */
    public static final Parameter<String> NAMING_SERVICE = Parameter.string("NamingService").absentMeans("use ESGM")
            .description("corbaloc URL of a naming service holding the ESGM, instead of ESGM");
    /** {@code ESGMName}: the ESGM's name in NamingService. */
    public static final Parameter<String> ESGM_NAME = Parameter.string("ESGMName").withDefault("ESGM")
            .description("the ESGM's name in NamingService");
    /** {@code ApplicationSpacesModuleInterface}: where TrajectorySets go. */
    public static final Parameter<RmiEndpoints.ModuleURL> APPLICATION_SPACES_MODULE = RmiEndpoints.ModuleURL
            .parameter("ApplicationSpacesModuleInterface").withDefaultText("//127.0.0.1/ApplicationSpacesModule")
            .description("the ApplicationSpacesModule the TrajectorySets are stored into");
    /** {@code BehaviourStateStream}: the stream of BehaviourState frames. */
    public static final Parameter<String> BEHAVIOUR_STATE_STREAM = Parameter.string("BehaviourStateStream")
            .withDefault("behaviour state").description("the stream of BehaviourState frames");
    /** {@code Streams}: the streams to record. */
    public static final Parameter<List<String>> STREAMS = Parameter.of("Streams", new ParameterType<List<String>>(
            "ALL, or stream names, comma-separated", (t, n, source) -> {
                List<String> l = ParameterType.list().parse(t, n, source);
                if (l.isEmpty()) {
                    throw source.error(n, "names no stream (give ALL or a comma-separated list)");
                }
                return l.size() == 1 && l.get(0).equalsIgnoreCase("ALL") ? List.of() : l;
            }, l -> l.isEmpty() ? "ALL" : String.join(", ", l))).withDefaultText("ALL")
            .description("the streams to record (the behaviour state is always recorded)");
    /** {@code StartAt}: where pulling starts. */
    public static final Parameter<String> START_AT = Parameter.choice("StartAt", "OLDEST", "LATEST").withDefault("OLDEST")
            .description("OLDEST: all the ESGM still holds; LATEST: frames from now on");
    /** {@code PullInterval}: ms between pulls. */
    public static final Parameter<Long> PULL_INTERVAL = Parameter.longInteger("PullInterval", 1, 60_000)
            .withDefault(50L).description("ms between pulls");
    /** {@code PreApplicationLength}: ms recorded before each application. */
    public static final Parameter<Long> PRE_APPLICATION_LENGTH = Parameter.longInteger("PreApplicationLength", 0,
            3_600_000).withDefault(1000L).description("ms recorded before the begin of each application");
    /** {@code PostApplicationLength}: ms recorded after each application. */
    public static final Parameter<Long> POST_APPLICATION_LENGTH = Parameter.longInteger("PostApplicationLength", 0,
            3_600_000).withDefault(1000L).description("ms recorded after the end of each application");
    /** {@code MaximumApplicationLength}: the longest application kept. */
    public static final Parameter<Long> MAXIMUM_APPLICATION_LENGTH = Parameter.longInteger("MaximumApplicationLength",
            1, 86_400_000).withDefault(60_000L).description("ms; a longer application is dropped with a warning");
    /** {@code ChannelGrace}: how long to wait for lagging streams. */
    public static final Parameter<Long> CHANNEL_GRACE = Parameter.longInteger("ChannelGrace", 0, 3_600_000)
            .withDefault(2000L).description("wall-clock ms to wait for streams lagging behind the behaviour state");
    /** {@code MaximumFramesPerPull}: frames asked for per pull. */
    public static final Parameter<Integer> MAXIMUM_FRAMES_PER_PULL = Parameter.integer("MaximumFramesPerPull", 1,
            1_000_000).withDefault(1000).description("frames asked for per pull");
    /** {@code ConnectTimeout}: ms a CORBA connect may take. */
    public static final Parameter<Long> CONNECT_TIMEOUT = Parameter.longInteger("ConnectTimeout", 1, 600_000)
            .withDefault(2000L).description("ms a CORBA connect may take (JacORB connect_timeout)");
    /** {@code ReplyTimeout}: ms a CORBA reply may take. */
    public static final Parameter<Long> REPLY_TIMEOUT = Parameter.longInteger("ReplyTimeout", 1, 600_000)
            .withDefault(2000L).description("ms a CORBA reply may take (JacORB pending_reply_timeout)");
    /** {@code ReconnectDelay}: the first back-off after a failure. */
    public static final Parameter<Long> RECONNECT_DELAY = Parameter.longInteger("ReconnectDelay", 1, 600_000)
            .withDefault(100L).description("first back-off after a failure, ms, doubling; for the ESGM and the store");
    /** {@code MaximumReconnectDelay}: the longest back-off. */
    public static final Parameter<Long> MAXIMUM_RECONNECT_DELAY = Parameter.longInteger("MaximumReconnectDelay", 1,
            3_600_000).withDefault(5000L).description("longest back-off, ms");
    /** {@code StoreTimeout}: ms the ApplicationSpacesModule may take to acknowledge a set. */
    public static final Parameter<Long> STORE_TIMEOUT = Parameter.longInteger("StoreTimeout", 1, 3_600_000)
            .withDefault(30_000L).description("ms the ApplicationSpacesModule may take to acknowledge a TrajectorySet "
                    + "before the call is abandoned and the set stored again (set IDs make that idempotent)");
    /** {@code StartMonitoring}: whether to monitor from the start. */
    public static final Parameter<Boolean> START_MONITORING = Parameter.flag("StartMonitoring").withDefault(true)
            .description("monitor from the start");
    /** {@code PlainIiopOnNetwork}: whether plain IIOP may reach an ESGM that is not on loopback. */
    public static final Parameter<Boolean> PLAIN_IIOP_ON_NETWORK = Parameter.flag("PlainIiopOnNetwork")
            .withDefault(false).description("true: plain IIOP to an ESGM or naming service that is not on loopback, for"
                    + " a closed lab network only (a warning at start); otherwise across hosts the ESGM is reached by a"
                    + " corbaloc:ssliop: URL over the deployment's TLS");

    /** The parameters this module accepts (ModuleManager -r checks config files against it). */
    public static final ParameterSchema PARAMETERS = ParameterSchema.of("BehaviourMonitoringModuleESGM", ESGM,
            NAMING_SERVICE, ESGM_NAME, APPLICATION_SPACES_MODULE, BEHAVIOUR_STATE_STREAM, STREAMS, START_AT,
            PULL_INTERVAL, PRE_APPLICATION_LENGTH, POST_APPLICATION_LENGTH, MAXIMUM_APPLICATION_LENGTH, CHANNEL_GRACE,
            MAXIMUM_FRAMES_PER_PULL, CONNECT_TIMEOUT, REPLY_TIMEOUT, RECONNECT_DELAY, MAXIMUM_RECONNECT_DELAY,
            STORE_TIMEOUT, START_MONITORING, PLAIN_IIOP_ON_NETWORK)
            .rule(p -> {
                if (ESGM.isGiven(p) && NAMING_SERVICE.isGiven(p)) {
                    throw p.error(NAMING_SERVICE.name(),
                            "give either ESGM (a URL) or NamingService (with ESGMName), not both");
                }
                if (ESGM_NAME.isGiven(p) && !NAMING_SERVICE.isGiven(p)) {
                    throw p.error(ESGM_NAME.name(), "needs NamingService");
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
    /** Runs {@link #pollTick} again and again, each run scheduling the next. */
    private final ScheduledExecutorService poller;
    private final Thread storer;
    private long pollBackoff;
    private final OutageReport esgmOutage;
    private final OutageReport storeOutage;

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
        asmLocation = APPLICATION_SPACES_MODULE.get(p);
        asmUrl = asmLocation.toString();
        stateStream = BEHAVIOUR_STATE_STREAM.get(p);
        List<String> streams = STREAMS.get(p);
        if (streams.isEmpty()) {
            wantedStreams = null;
        } else {
            Set<String> s = new LinkedHashSet<>(streams);
            s.add(stateStream);
            wantedStreams = s;
        }
        startAtOldest = START_AT.get(p).equals("OLDEST");
        pullInterval = PULL_INTERVAL.get(p);
        long pre = PRE_APPLICATION_LENGTH.get(p);
        long post = POST_APPLICATION_LENGTH.get(p);
        long max = MAXIMUM_APPLICATION_LENGTH.get(p);
        long grace = CHANNEL_GRACE.get(p);
        maxFramesPerPull = MAXIMUM_FRAMES_PER_PULL.get(p);
        long connectTimeout = CONNECT_TIMEOUT.get(p);
        replyTimeout = REPLY_TIMEOUT.get(p);
        reconnectDelay = RECONNECT_DELAY.get(p);
        maxReconnectDelay = Math.max(reconnectDelay, MAXIMUM_RECONNECT_DELAY.get(p));
        storeTimeout = STORE_TIMEOUT.get(p);
        boolean start = START_MONITORING.get(p);
        boolean plainOnNetwork = PLAIN_IIOP_ON_NETWORK.get(p);
        checkEsgmTransport(p, plainOnNetwork);
        recorder = new ApplicationRecorder(stateStream, pre, post, max, grace, this::warn);
        orb = EsgmOrbs.newClientOrb(connectTimeout, replyTimeout, plainOnNetwork);
        esgm = NAMING_SERVICE.isGiven(p)
                ? EsgmConnection.inNamingService(orb, NAMING_SERVICE.get(p), ESGM_NAME.get(p))
                : EsgmConnection.atUrl(orb, ESGM.get(p));
        monitoring = start;
        storeCalls = java.util.concurrent.Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, id + " store call");
            t.setDaemon(true);
            return t;
        });
        esgmOutage = new OutageReport(LOG, id + ": ESGM " + esgm.location());
        storeOutage = new OutageReport(LOG, id + ": ApplicationSpacesModule " + asmUrl);
        pollBackoff = reconnectDelay;
        poller = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, id + " ESGM poller");
            t.setDaemon(true);
            return t;
        });
        storer = new Thread(this::storeLoop, id + " TrajectorySet storer");
        storer.setDaemon(true);
        poller.execute(this::pollTick);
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
        Parameter<String> parameter = NAMING_SERVICE.isGiven(p) ? NAMING_SERVICE : ESGM;
        String url = parameter.get(p);
        for (IiopTransport.Endpoint e : IiopTransport.endpoints(url)) {
            if (e.tls() && DeploymentTls.installed().isEmpty()) {
                throw p.error(parameter.name(), "'" + url + "' asks for TLS (ssliop), and this JVM has no TLS settings:"
                        + " give the module's config " + String.join(", ", ModuleParameters.TLS));
            }
            if (!e.tls() && !e.loopback()) {
                if (!plainOnNetwork) {
                    throw p.error(parameter.name(), "'" + url + "' names " + e.host() + ", which is not a loopback"
                            + " address: across hosts the ESGM speaks IIOP over TLS (corbaloc:ssliop:" + e.host()
                            + ":<port>/<key>, with this JVM's TLS settings), or set " + PLAIN_IIOP_ON_NETWORK.name()
                            + " to true on a closed lab network");
                }
                LOG.warn("{}: {} is true: the ESGM at {} is read over plain IIOP; anyone on that network can read or"
                        + " forge its frames. Use this on a closed lab network only.", id, PLAIN_IIOP_ON_NETWORK.name(),
                        e.host());
            }
        }
    }

    // ------------------------------------------------------------------ pulling

    /**
     * One pull of every stream, on the poller: then the next run is scheduled, PullInterval after
     * this one began, or after the back-off where the ESGM did not answer.
     */
    private void pollTick() {
        if (!running) {
            return;
        }
        long t0 = System.currentTimeMillis();
        long next = pullInterval;
        try {
            next = pollOnce(t0);
        } finally {
            if (running) {
                try {
                    poller.schedule(this::pollTick, next, TimeUnit.MILLISECONDS);
                } catch (java.util.concurrent.RejectedExecutionException e) {
                    // shut down meanwhile
                }
            }
        }
    }

    /** Returns the milliseconds until the next run. */
    private long pollOnce(long t0) {
        if (resetRequested) {
            recorder.reset();
            resetRequested = false;
        }
        if (monitoring) {
            try {
                pullOnce();
                if (disconnected) {
                    esgmOutage.recovered();
                    LOG.info("{}: pulling resumes where it stopped", id);
                    disconnected = false;
                }
                pollBackoff = reconnectDelay;
            } catch (EsgmUnavailableException e) {
                long wait = pollBackoff;
                record(e.getMessage() + "; retrying in " + wait + " ms");
                esgmOutage.failed(e.reason());
                disconnected = true;
                pollBackoff = Math.min(pollBackoff * 2, maxReconnectDelay);
                return wait;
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
        return Math.max(0, pullInterval - (System.currentTimeMillis() - t0));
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
                storeOutage.recovered();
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
                String m = "TrajectorySet " + r.set().getID() + " of '" + r.behaviour() + "' could not be stored into "
                        + asmUrl + " (" + e + ")";
                record(m + "; retrying in " + backoff + " ms");
                storeOutage.failed(m);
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
        if (!running && poller.isTerminated() && !storer.isAlive()) {
            return;
        }
        monitoring = false;
        running = false;
        poller.shutdown();
        boolean pollerDone = awaitTermination(poller, replyTimeout + 1000);
        if (flush && pollerDone) {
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
        LOG.warn("{}: {}", id, message);
        record(message);
    }

    /** Keeps {@code message} as the last error and among the warnings, without logging it. */
    private void record(String message) {
        String m = id + ": " + message;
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

    private static boolean awaitTermination(ScheduledExecutorService e, long millis) {
        try {
            return e.awaitTermination(millis, TimeUnit.MILLISECONDS);
        } catch (InterruptedException x) {
            Thread.currentThread().interrupt();
            return e.isTerminated();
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
