package macs.ofai.learning.modules.learningcontrol;

import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.ReentrantLock;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import macs.ofai.learning.io.OutOfMemoryReport;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.ControlModule;
import macs.ofai.learning.parameters.Parameter;
import macs.ofai.tools.OutageReport;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;

/**
 * The common machinery of the Learning Control's sub-modules (spec 3.1, 3.3.3): every
 * {@code UpdateInterval} seconds (a decimal fraction is allowed) it runs {@link #check()}, which
 * looks at the ApplicationSpacesModule named by parameter {@code ApplicationSpacesModuleInterface}
 * and invokes the module it controls where needed. Remote modules are looked up when first needed
 * and again after a failure, so the modules can be started in any order and restarted; a failing
 * check is recorded ({@link #getLastError()}) and retried at the next interval. A check never
 * runs twice at once ({@link #checkNow()} waits for a running periodic one).
 *
 * <p>The invocations a check makes run per space ({@link #runFor}): on worker threads, at most
 * {@value #CONCURRENT_INVOCATIONS} at once and one per space, so that a space whose partitioning
 * takes minutes keeps no other space waiting; a periodic check does not wait for them, and skips
 * a space whose last invocation still runs. {@link #checkNow()} waits for the invocations it made.
 * An OutOfMemoryError of a check or an invocation is recorded as such, naming the space, and the
 * checks go on.
 */
public abstract class PollingControlModule implements ControlModule, AutoCloseable {

    /** {@code UpdateInterval}: seconds between two checks (a decimal fraction is allowed). */
    public static final Parameter<Double> UPDATE_INTERVAL = Parameter.decimal("UpdateInterval")
            .within(v -> v > 0 && v <= 86_400, "(0, 86400]").required().description("seconds between two checks");
    /** {@code ApplicationSpacesModuleInterface}: {@code //host[:port]/ID} of the observed ApplicationSpacesModule. */
    public static final Parameter<RmiEndpoints.ModuleURL> APPLICATION_SPACES_MODULE = RmiEndpoints.ModuleURL
            .parameter("ApplicationSpacesModuleInterface").required().description("the observed ApplicationSpacesModule");
    /** {@code Partitioner}: the name of the Partitioner a following module follows. */
    public static final Parameter<String> PARTITIONER = Parameter.string("Partitioner")
            .absentMeans("each space's only one").description("the name of the Partitioner to follow");

    /** The schema every control module starts from ({@code module}: its class's simple name). */
    protected static ParameterSchema baseSchema(String module) {
        return ParameterSchema.of(module, UPDATE_INTERVAL, APPLICATION_SPACES_MODULE);
    }

    /** The schema of the control modules that follow a space's Partitioner. */
    protected static ParameterSchema followingSchema(String module) {
        return baseSchema(module).and(PARTITIONER);
    }

    private final String id;
    private final String followedPartitioner;
    private final long intervalMillis;
    private final RmiEndpoints.ModuleURL appModuleURL;
    private final Map<RmiEndpoints.ModuleURL, Remote> stubs = new ConcurrentHashMap<>();
    private final ScheduledExecutorService timer;
    private final ExecutorService workers;
    private final Set<String> busy = ConcurrentHashMap.newKeySet();
    /** Set while {@link #checkNow()} runs a check: its invocations are waited for. */
    private final ThreadLocal<Boolean> waiting = ThreadLocal.withInitial(() -> false);

    /** The most invocations of the controlled module running at once (each for another space). */
    public static final int CONCURRENT_INVOCATIONS = 4;
    private final ReentrantLock checking = new ReentrantLock();
    private final AtomicLong invocations = new AtomicLong();
    private volatile String lastError;
    private volatile boolean running = true;
    /** The modules this one cannot reach, or whose invocation fails, by URL or task. */
    private final Map<String, OutageReport> outages = new ConcurrentHashMap<>();
    /** The log of the concrete control module. */
    protected final Logger log = LoggerFactory.getLogger(getClass());

    protected PollingControlModule(ParameterProvider p, ParameterSchema schema, String defaultID) {
        schema.check(p);
        String mid = p.getModuleID();
        this.id = mid == null || mid.isBlank() ? defaultID : mid;
        this.intervalMillis = Math.max(1L, Math.round(UPDATE_INTERVAL.get(p) * 1000.0));
        this.appModuleURL = APPLICATION_SPACES_MODULE.get(p);
        this.followedPartitioner = PARTITIONER.get(p);
        this.timer = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, id + "-check");
            t.setDaemon(true);
            return t;
        });
        AtomicLong workerCount = new AtomicLong();
        this.workers = Executors.newFixedThreadPool(CONCURRENT_INVOCATIONS, r -> {
            Thread t = new Thread(r, id + "-invoke-" + workerCount.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Runs one space's invocation {@code work} on a worker thread, unless one for {@code spaceID}
     * still runs. Within {@link #checkNow()} the call waits for it and returns whether it acted;
     * within a periodic check it returns false at once (the work goes on).
     *
     * @param what what the work does, for the error recorded where it fails ("partitioning 'lift'")
     * @param work returns whether it acted; its failures are recorded with {@link #failed}
     */
    protected final boolean runFor(String spaceID, String what, Callable<Boolean> work) {
        if (!busy.add(spaceID)) {
            return false;
        }
        Future<Boolean> f;
        try {
            f = workers.submit(() -> {
                try {
                    return work.call();
                } catch (OutOfMemoryError e) {
                    failed(what, new RemoteException(OutOfMemoryReport.message(what)));
                    return false;
                } catch (Exception e) {
                    failed(what, e);
                    return false;
                } finally {
                    busy.remove(spaceID);
                }
            });
        } catch (RejectedExecutionException e) {
            busy.remove(spaceID);
            return false;
        }
        if (!waiting.get()) {
            return false;
        }
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        } catch (ExecutionException e) {
            failed(what, e.getCause() instanceof Exception x ? x : e);
            return false;
        }
    }

    /** Whether an invocation for {@code spaceID} runs now. */
    public boolean isBusy(String spaceID) {
        return busy.contains(spaceID);
    }

    /** Starts the periodic checks; subclasses call it last in their constructor. */
    protected final void startChecking() {
        timer.scheduleWithFixedDelay(this::periodicCheck, intervalMillis, intervalMillis, TimeUnit.MILLISECONDS);
    }

    private void periodicCheck() {
        if (!running) {
            return;
        }
        try {
            check(false);
        } catch (RuntimeException e) {
            // recorded by check; the next interval retries
        }
    }

    /** Runs one check now and waits for the invocations it makes. @return the spaces acted on */
    protected final Set<String> checkNowInternal() {
        return check(true);
    }

    private Set<String> check(boolean wait) {
        checking.lock();
        try {
            waiting.set(wait);
            return check();
        } catch (RemoteException | NotBoundException e) {
            stubs.clear(); // look everything up again next time: a module may have been restarted
            lastError = e.toString();
            outage(appModuleURL.toString()).failed(e.toString());
            return Set.of();
        } catch (RuntimeException e) {
            lastError = e.toString();
            throw e;
        } catch (OutOfMemoryError e) {
            lastError = OutOfMemoryReport.message("checking " + appModuleURL);
            return Set.of();
        } finally {
            waiting.remove();
            checking.unlock();
        }
    }

    /**
     * One check: look at the ApplicationSpacesModule and invoke where needed.
     *
     * @return the IDs of the spaces acted on
     */
    protected abstract Set<String> check() throws RemoteException, NotBoundException;

    /** The observed ApplicationSpacesModule (it answers: its outage, if any, has ended). */
    protected final ApplicationSpacesModuleInterface appModule() throws RemoteException, NotBoundException {
        ApplicationSpacesModuleInterface a = lookup(appModuleURL, ApplicationSpacesModuleInterface.class);
        a.getID();
        recovered(appModuleURL.toString());
        return a;
    }

    /** The module at {@code url}, looked up once and kept until a check fails. */
    protected final <T extends Remote> T lookup(RmiEndpoints.ModuleURL url, Class<T> type)
            throws RemoteException, NotBoundException {
        Remote r = stubs.get(url);
        if (r == null) {
            r = url.lookup(type);
            stubs.put(url, r);
        }
        return type.cast(r);
    }

    private OutageReport outage(String what) {
        return outages.computeIfAbsent(what, w -> new OutageReport(log, id + ": " + w));
    }

    /** Says (once) that {@code what} (a module's URL, a task) works again, where it did not. */
    protected final void recovered(String what) {
        OutageReport o = outages.get(what);
        if (o != null) {
            o.recovered();
        }
    }

    /** Counts one invocation of the controlled module. */
    protected final void invoked() {
        invocations.incrementAndGet();
    }

    /**
     * Records a failure of one space's invocation without stopping the others; it is logged once,
     * then at growing intervals while it lasts ({@link OutageReport}).
     */
    protected final void failed(String what, Exception e) {
        lastError = what + ": " + e;
        if (e instanceof RemoteException) {
            stubs.clear();
        }
        outage(what).failed(e.toString());
    }

    /** "1 DSG", "2 DSGs": for the log lines. */
    protected static String plural(long n, String word) {
        return n + " " + word + (n == 1 ? "" : "s");
    }

    /** Records that {@code what} succeeded (ending the report of its failures, if any). */
    protected final void succeeded(String what) {
        recovered(what);
    }

    @Override
    public String getID() {
        return id;
    }

    @Override
    public boolean isRunning() {
        return running;
    }

    @Override
    public long getNumberOfInvocations() {
        return invocations.get();
    }

    @Override
    public String getLastError() {
        return lastError;
    }

    /** The check interval in milliseconds. */
    public long getUpdateIntervalMillis() {
        return intervalMillis;
    }

    /** Stops the periodic checks and waits for a running one to end (at most 30 s). */
    public void stopModule() {
        close();
    }

    @Override
    public void close() {
        running = false;
        timer.shutdown();
        workers.shutdown();
        try {
            if (!timer.awaitTermination(30, TimeUnit.SECONDS)) {
                timer.shutdownNow();
            }
            if (!workers.awaitTermination(30, TimeUnit.SECONDS)) {
                workers.shutdownNow();
            }
        } catch (InterruptedException e) {
            timer.shutdownNow();
            workers.shutdownNow();
            Thread.currentThread().interrupt();
        }
    }

    /**
     * The Partitioner name to follow in {@code partitioners}: {@code configured} where given,
     * else the only one; null where there is none (or several and none configured).
     */
    protected static String partitionerToFollow(Map<String, Long> partitioners, String configured) {
        if (configured != null) {
            return partitioners.containsKey(configured) ? configured : null;
        }
        return partitioners.size() == 1 ? partitioners.keySet().iterator().next() : null;
    }

    /**
     * A space of the observed ApplicationSpacesModule, its status, and the Partitioner to follow
     * in it.
     */
    protected record Followed(String spaceID, macs.ofai.learning.modules.rmi.ApplicationSpaceStatus status,
                              String partitioner) {
    }

    /**
     * The spaces of {@code asm} that have a Partitioner to follow ({@link #partitionerToFollow}
     * with this module's {@code Partitioner} parameter), in ID order, with their status.
     */
    protected final java.util.List<Followed> followedSpaces(ApplicationSpacesModuleInterface asm)
            throws RemoteException {
        String configured = followedPartitioner;
        java.util.List<Followed> out = new java.util.ArrayList<>();
        for (String spaceID : asm.getApplicationSpaceIDs()) {
            macs.ofai.learning.modules.rmi.ApplicationSpaceStatus status = asm.getStatus(spaceID);
            if (status == null) {
                continue;
            }
            String name = partitionerToFollow(status.partitioners(), configured);
            if (name != null) {
                out.add(new Followed(spaceID, status, name));
            }
        }
        return out;
    }
}
