package macs.ofai.tools;

import java.io.ObjectInputFilter;
import java.lang.module.ModuleDescriptor;
import java.lang.module.ModuleFinder;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;
import java.rmi.Remote;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BinaryOperator;

import macs.ofai.learning.data.TrajectorySet;

/**
 * The deserialisation filter every RMI endpoint and every stored Java-serialised file of the
 * learning architecture is read through (DESIGN.md section 9).
 *
 * <p><b>Classes.</b> It admits the project's classes ({@code macs.ofai.*}), the JDK's plain value
 * types (boxed primitives, String, enums and records of admitted packages, java.util collections,
 * java.time), what RMI itself needs to pass stubs and exceptions (java.rmi.*, the JDK's remote
 * reference classes, dynamic proxies whose interfaces are all admitted), arrays of admitted types,
 * and the packages a config explicitly admits ({@link #admitPackage}, which refuses the JDK's and
 * the platform's namespaces: see {@link #checkAdmissible}). Everything else is REJECTED before it
 * is instantiated, at any depth of the graph.
 *
 * <p><b>Bounds, per stream</b> (one stream is one RMI call's arguments or result, or one stored
 * record). Whatever the stream holds:
 * <ul>
 * <li>graphs at most {@value #MAX_DEPTH} deep (the deepest object the interfaces pass, a whole
 * ApplicationSpacesModule, is 13; a nested HashSet bomb of depth 20 costs milliseconds, where the
 * cost doubles with every further level);</li>
 * <li>arrays of at most {@value #MAX_ARRAY} elements (the project's long arrays travel in chunks of
 * {@value macs.ofai.learning.data.internal.ChunkedArray#CHUNK}: see
 * {@link macs.ofai.learning.data.internal.ChunkedArray});</li>
 * <li>the arrays claimed so far at most {@value #CLAIM_SLACK} bytes beyond the bytes received: a
 * stream allocates memory as its data arrives, not on the word of a length field (about 40
 * requests of 69 bytes, each claiming a {@code double[1000000]}, used to pin a 256 MB heap).</li>
 * </ul>
 * <p><b>Bounds, over all streams.</b> What the streams being read claim beyond the bytes they
 * received, less {@value #FREE_SLACK} bytes each (what a small call needs, never refused), is at
 * most {@link #globalSlack()} bytes together (a quarter of the heap, at least 16 MiB): 450
 * connections each claiming a {@code double[65536]} on 95 bytes used to exhaust a 256 MiB module.
 * A stream whose claim would exceed it is REJECTED with a message saying so (logged at most once a
 * second); a stream's share is given back as its data arrives, and when it is collected.
 * and, by what the stream's first top-level object is:
 * <ul>
 * <li>a {@link TrajectorySet} (an {@code addTrajectorySet} call): at most
 * {@link TrajectorySet#MAX_SERIAL_BYTES} bytes and {@link #SET_REFERENCES} references, what the
 * documented maximum of a set needs;</li>
 * <li>anything else (derived objects, whole spaces read by a client): at most the JVM's maximum
 * heap in bytes and a reference per 16 bytes of it — a stream larger than that could not be held
 * anyway.</li>
 * </ul>
 *
 * <p><b>Stubs.</b> A deserialised remote stub makes the JVM connect to the host and port it
 * names. The streams of a module's incoming calls ({@link #forExportOf}) admit a stub only as a
 * top-level argument, only where one of the module's remote interfaces has a parameter of a
 * remote type, and only a stub of such a type; every other stub, at any depth, is REJECTED. Other
 * streams (results read by a client, the registry's own) admit stubs as RMI needs them.
 *
 * <p>Installed JVM-wide as a filter <em>factory</em> ({@link #install()}): every stream gets a
 * fresh {@link StreamFilter} (the bounds are counted per stream), merged with whatever filter the
 * stream's owner asks for (the registry's and DGC's built-in filters, a module's export filter);
 * a class must pass both. The same can be had with
 * {@code -Djdk.serialFilterFactory=macs.ofai.tools.SerialFilter$Factory}.
 */
public final class SerialFilter implements ObjectInputFilter {

    /** The deepest graph a stream may hold. */
    public static final long MAX_DEPTH = 20;
    /** The most elements of one array. */
    public static final long MAX_ARRAY = 65_536;
    /** How many bytes the arrays claimed so far may exceed the bytes received. */
    public static final long CLAIM_SLACK = 1L << 20;
    /** The part of a stream's claims beyond its bytes that does not count against {@link #globalSlack()}. */
    public static final long FREE_SLACK = 64L << 10;
    /** What the streams being read claim beyond their bytes and {@link #FREE_SLACK}, together. */
    private static final java.util.concurrent.atomic.AtomicLong OUTSTANDING = new java.util.concurrent.atomic.AtomicLong();
    private static final java.lang.ref.Cleaner CLEANER = java.lang.ref.Cleaner.create();
    private static final java.util.concurrent.atomic.AtomicLong LAST_COLLECTION = new java.util.concurrent.atomic.AtomicLong();
    private static final java.util.concurrent.atomic.AtomicLong LAST_WARNING = new java.util.concurrent.atomic.AtomicLong();

    /**
     * The most bytes all streams together may claim beyond what they received and
     * {@link #FREE_SLACK} each: system property {@code macs.serial.globalSlack}, default a quarter
     * of the maximum heap, at least 16 MiB.
     */
    public static long globalSlack() {
        return Long.getLong("macs.serial.globalSlack", Math.max(16L << 20, Runtime.getRuntime().maxMemory() / 4));
    }

    /** What the streams being read hold against {@link #globalSlack()} now, in bytes. */
    public static long outstanding() {
        return OUTSTANDING.get();
    }

    /** A stream's share of the global budget; released by its filter or, when collected, by the cleaner. */
    private static final class Share implements Runnable {
        private long held;

        /** Sets the share to {@code want} bytes if the budget allows; false (unchanged) where it does not. */
        synchronized boolean set(long want) {
            long delta = want - held;
            if (delta <= 0) {
                OUTSTANDING.addAndGet(delta);
                held = want;
                return true;
            }
            long limit = globalSlack();
            while (true) {
                long now = OUTSTANDING.get();
                if (now + delta > limit) {
                    return false;
                }
                if (OUTSTANDING.compareAndSet(now, now + delta)) {
                    held = want;
                    return true;
                }
            }
        }

        @Override
        public synchronized void run() {
            OUTSTANDING.addAndGet(-held);
            held = 0;
        }
    }

    /**
     * Takes {@code want} bytes for {@code share}; where the budget is spent, once every 2 s, asks
     * for a collection (shares of streams already done are given back when they are collected)
     * and tries again.
     */
    private static boolean take(Share share, long want) {
        if (share.set(want)) {
            return true;
        }
        long now = System.nanoTime();
        long last = LAST_COLLECTION.get();
        if (now - last > 2_000_000_000L && LAST_COLLECTION.compareAndSet(last, now)) {
            System.gc();
            try {
                Thread.sleep(50); // the cleaner runs the released shares' actions meanwhile
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            return share.set(want);
        }
        return false;
    }

    /** The most references of a stream holding a TrajectorySet: four a sample and 1 Mi for the rest. */
    public static final long SET_REFERENCES = 4L * TrajectorySet.MAX_SAMPLES + (1L << 20);

    private static final Set<String> JDK_CLASSES = Set.of(
            "java.lang.String", "java.lang.Boolean", "java.lang.Character", "java.lang.Byte",
            "java.lang.Short", "java.lang.Integer", "java.lang.Long", "java.lang.Float", "java.lang.Double",
            "java.lang.Number", "java.lang.Enum", "java.lang.Record", "java.lang.Object",
            "java.lang.StackTraceElement", "java.lang.Throwable", "java.lang.Exception",
            "java.lang.RuntimeException", "java.lang.Error", "java.lang.IllegalArgumentException",
            "java.lang.IllegalStateException", "java.lang.NullPointerException",
            "java.lang.UnsupportedOperationException", "java.lang.IndexOutOfBoundsException",
            "java.lang.ClassCastException", "java.lang.ArithmeticException", "java.lang.SecurityException",
            "java.lang.OutOfMemoryError", "java.lang.StackOverflowError", "java.lang.VirtualMachineError",
            "java.lang.NumberFormatException", "java.lang.InterruptedException",
            "java.math.BigInteger", "java.math.BigDecimal",
            "java.io.IOException", "java.io.UncheckedIOException", "java.io.EOFException",
            "java.io.InvalidClassException", "java.io.InvalidObjectException",
            "java.io.NotSerializableException", "java.io.ObjectStreamException",
            "java.io.FileNotFoundException", "java.nio.file.NoSuchFileException",
            "java.nio.file.FileSystemException", "java.nio.file.AccessDeniedException",
            // remote references: what a stub is made of (UnicastRef is Externalizable and reads its
            // endpoint with plain data calls, not objects)
            "sun.rmi.server.UnicastRef", "sun.rmi.server.UnicastRef2",
            "sun.rmi.transport.DGCImpl_Stub", "sun.rmi.registry.RegistryImpl_Stub",
            "sun.rmi.transport.LiveRef", "java.lang.reflect.Proxy");

    /** The classes a remote stub is made of, besides the dynamic proxy itself. */
    private static final Set<String> STUB_CLASSES = Set.of(
            "java.lang.reflect.Proxy", "java.rmi.server.RemoteObjectInvocationHandler", "java.rmi.server.RemoteStub",
            "java.rmi.server.RemoteObject", "sun.rmi.server.UnicastRef", "sun.rmi.server.UnicastRef2",
            "sun.rmi.transport.LiveRef", "sun.rmi.transport.DGCImpl_Stub", "sun.rmi.registry.RegistryImpl_Stub",
            "java.rmi.activation.ActivationID", "javax.management.remote.rmi.RMIServerImpl_Stub");

    /** java.util collections and helpers that are plain data (no comparators or handlers run). */
    private static final List<String> JDK_PREFIXES = List.of(
            "java.util.", "java.time.", "java.rmi.");

    /** Known gadget carriers inside java.util that are refused although the package is admitted. */
    private static final Set<String> REFUSED = Set.of(
            "java.util.PriorityQueue", "java.util.concurrent.PriorityBlockingQueue",
            "java.util.TreeMap$Comparator", "java.util.Comparator");

    /**
     * Namespaces no config may admit: the JDK's and the platform's (DESIGN.md section 9). Besides
     * these, every package of a module of the running JDK is refused, and every prefix of one
     * ({@code com} is a prefix of {@code com.sun}, {@code org} of {@code org.w3c}).
     */
    public static final List<String> PLATFORM_NAMESPACES = List.of(
            "java", "javax", "jdk", "sun", "com.sun", "com.oracle", "org.w3c", "org.xml", "org.ietf", "org.omg",
            "org.jcp", "netscape", "org.jacorb", "org.slf4j", "com.fazecast", "org.postgresql",
            "org.sqlite", "org.junit", "org.opentest4j", "org.apiguardian", "com.code_intelligence");

    /** The project's own namespace, admitted always; a config may not admit a prefix of it. */
    private static final String PROJECT = "macs.ofai";

    private static volatile Set<String> systemPackages;

    /** The one class policy (made after the constants above, which its constructor may use). */
    public static final SerialFilter INSTANCE = new SerialFilter();

    private final List<String> admittedPackages = new CopyOnWriteArrayList<>(List.of(PROJECT + "."));

    private SerialFilter() {
        String extra = System.getProperty("macs.serialFilter.admit");
        if (extra != null) {
            for (String p : extra.split("[,\\s]+")) {
                if (!p.isBlank()) {
                    admitPackage(p);
                }
            }
        }
    }

    /**
     * The package named {@code pkg} (a trailing {@code .*} dropped), where a config may admit it:
     * a well-formed package name that is none of {@link #PLATFORM_NAMESPACES}, not inside one, not
     * a prefix of one, and neither a package of the running JDK's modules nor a prefix of one.
     *
     * @return the package name, stripped
     * @throws IllegalArgumentException saying why otherwise
     */
    public static String checkAdmissible(String pkg) {
        String p = pkg == null ? "" : pkg.strip();
        if (p.endsWith(".*")) {
            p = p.substring(0, p.length() - 2);
        }
        if (p.isEmpty() || !p.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
            throw new IllegalArgumentException("'" + pkg + "' is not a package name");
        }
        if (PROJECT.startsWith(p + ".")) {
            throw new IllegalArgumentException("package '" + p + "' contains the project's namespace " + PROJECT
                    + " and more: a config can admit packages of its own classes only");
        }
        for (String ns : PLATFORM_NAMESPACES) {
            if (p.equals(ns) || p.startsWith(ns + ".") || ns.startsWith(p + ".")) {
                throw new IllegalArgumentException("package '" + p + "' lies in or contains the platform's namespace "
                        + ns + ", which a config cannot admit (name the package of your own classes, e.g. org.example.modules)");
            }
        }
        for (String sys : systemPackages()) {
            if (sys.equals(p) || sys.startsWith(p + ".") || p.startsWith(sys + ".")) {
                throw new IllegalArgumentException("package '" + p + "' lies in or contains the JDK's package " + sys
                        + ", which a config cannot admit");
            }
        }
        return p;
    }

    private static Set<String> systemPackages() {
        Set<String> s = systemPackages;
        if (s == null) {
            Set<String> all = new HashSet<>();
            for (var ref : ModuleFinder.ofSystem().findAll()) {
                ModuleDescriptor d = ref.descriptor();
                all.addAll(d.packages());
            }
            s = Set.copyOf(all);
            systemPackages = s;
        }
        return s;
    }

    /**
     * Admits the classes of package {@code pkg} and its sub-packages (a config's explicitly
     * admitted package, whose Partitioners etc. cross RMI).
     *
     * @throws IllegalArgumentException as {@link #checkAdmissible} says
     */
    public void admitPackage(String pkg) {
        String prefix = checkAdmissible(pkg) + ".";
        if (!admittedPackages.contains(prefix)) {
            admittedPackages.add(prefix);
        }
    }

    /** The admitted package prefixes ("macs.ofai." and those admitted since). */
    public List<String> getAdmittedPackages() {
        return List.copyOf(admittedPackages);
    }

    /**
     * The class policy alone, with the depth and array bounds (no per-stream counting): for a
     * caller that sets a filter on one stream itself, prefer {@link #forStream()}.
     */
    @Override
    public Status checkInput(FilterInfo info) {
        if (info.depth() > MAX_DEPTH || info.arrayLength() > MAX_ARRAY) {
            return Status.REJECTED;
        }
        Class<?> c = info.serialClass();
        if (c == null) {
            return Status.UNDECIDED;
        }
        return admits(c) ? Status.ALLOWED : Status.REJECTED;
    }

    /** Whether class {@code c} may be deserialised. */
    public boolean admits(Class<?> c) {
        while (c.isArray()) {
            c = c.getComponentType();
        }
        if (c.isPrimitive()) {
            return true;
        }
        if (Proxy.isProxyClass(c)) {
            for (Class<?> i : c.getInterfaces()) {
                if (!admits(i)) {
                    return false;
                }
            }
            return true;
        }
        if (Throwable.class.isAssignableFrom(c) && c.getName().startsWith("java.")) {
            return true; // the JDK's exceptions are plain data: message, cause, stack trace
        }
        return admitsName(c.getName());
    }

    /** Whether the class of that binary name may be deserialised. */
    public boolean admitsName(String name) {
        if (REFUSED.contains(name)) {
            return false;
        }
        if (JDK_CLASSES.contains(name)) {
            return true;
        }
        for (String p : JDK_PREFIXES) {
            if (name.startsWith(p)) {
                return true;
            }
        }
        for (String p : admittedPackages) {
            if (name.startsWith(p)) {
                return true;
            }
        }
        return false;
    }

    /** Whether {@code c} is (part of) a remote stub: a dynamic proxy, a RemoteStub, a remote reference. */
    static boolean isStub(Class<?> c) {
        if (Proxy.isProxyClass(c)) {
            return true;
        }
        for (Class<?> k = c; k != null; k = k.getSuperclass()) {
            if (STUB_CLASSES.contains(k.getName())) {
                return true;
            }
        }
        return false;
    }

    /** A fresh filter for one stream of no particular owner (a stored record, a client's result). */
    public static StreamFilter forStream() {
        return new StreamFilter(null);
    }

    /**
     * A fresh filter for one stored record of at most {@code maxBytes} bytes (a file's record
     * read back), which admits no stub.
     */
    public static StreamFilter forStoredRecord(long maxBytes) {
        StreamFilter f = new StreamFilter(StubPolicy.NONE);
        f.maxBytes = maxBytes;
        f.limitsChosen = true;
        return f;
    }

    /**
     * The filter to export {@code module} with: its incoming calls' streams admit a stub only
     * where one of its remote interfaces takes one (see the class description).
     */
    public static ObjectInputFilter forExportOf(Remote module) {
        return StubPolicy.of(module.getClass());
    }

    /**
     * Which stubs the incoming calls of one exported object admit: those of the remote types its
     * remote interfaces' methods take as parameters, as top-level arguments only.
     */
    public record StubPolicy(Set<Class<?>> types) implements ObjectInputFilter {
        /** A policy that admits no stub at all. */
        public static final StubPolicy NONE = new StubPolicy(Set.of());

        /** The policy of objects of class {@code c}. */
        public static StubPolicy of(Class<?> c) {
            Set<Class<?>> types = new LinkedHashSet<>();
            for (Class<?> k = c; k != null; k = k.getSuperclass()) {
                for (Class<?> i : k.getInterfaces()) {
                    collect(i, types, new HashSet<>());
                }
            }
            return new StubPolicy(Set.copyOf(types));
        }

        private static void collect(Class<?> i, Set<Class<?>> types, Set<Class<?>> seen) {
            if (!seen.add(i) || !Remote.class.isAssignableFrom(i)) {
                return;
            }
            for (Method m : i.getMethods()) {
                for (Class<?> p : m.getParameterTypes()) {
                    if (Remote.class.isAssignableFrom(p)) {
                        types.add(p);
                    }
                }
            }
            for (Class<?> s : i.getInterfaces()) {
                collect(s, types, seen);
            }
        }

        boolean admitsProxy(Class<?> proxy) {
            for (Class<?> i : proxy.getInterfaces()) {
                for (Class<?> t : types) {
                    if (t.isAssignableFrom(i) && t != Remote.class) {
                        return true;
                    }
                }
            }
            return types.contains(Remote.class);
        }

        /** On its own (not merged by the factory) the policy decides nothing. */
        @Override
        public Status checkInput(FilterInfo info) {
            return Status.UNDECIDED;
        }

        @Override
        public String toString() {
            TreeSet<String> names = new TreeSet<>();
            types.forEach(t -> names.add(t.getName()));
            return "stubs of " + (names.isEmpty() ? "no type" : names);
        }
    }

    /**
     * The filter of one stream: the class policy of {@link #INSTANCE}, and the bounds and stub
     * policy of the class description, counted over this stream.
     */
    public static final class StreamFilter implements ObjectInputFilter {
        private StubPolicy stubs;
        private boolean limitsChosen;
        private long maxBytes = Runtime.getRuntime().maxMemory();
        private long maxReferences = Math.max(1L << 20, Runtime.getRuntime().maxMemory() / 16);
        private long claimed;
        private boolean topLevelStubAdmitted;
        private Share share;

        StreamFilter(StubPolicy stubs) {
            this.stubs = stubs;
        }

        /** This filter with the stub policy of an exported object (the factory applies it). */
        StreamFilter withStubs(StubPolicy policy) {
            this.stubs = policy;
            return this;
        }

        @Override
        public Status checkInput(FilterInfo info) {
            Class<?> c = info.serialClass();
            if (!limitsChosen && c != null && info.depth() == 1) {
                limitsChosen = true;
                if (c == TrajectorySet.class) {
                    maxBytes = TrajectorySet.MAX_SERIAL_BYTES;
                    maxReferences = SET_REFERENCES;
                }
            }
            if (info.depth() > MAX_DEPTH || info.arrayLength() > MAX_ARRAY || info.streamBytes() > maxBytes
                    || info.references() > maxReferences) {
                return Status.REJECTED;
            }
            if (info.arrayLength() >= 0 && c != null) {
                claimed += info.arrayLength() * elementBytes(c.getComponentType());
                if (claimed > info.streamBytes() + CLAIM_SLACK) {
                    return Status.REJECTED;
                }
            }
            long beyond = Math.max(0, claimed - info.streamBytes() - FREE_SLACK);
            if (beyond > 0 || share != null) {
                if (share == null) {
                    share = new Share();
                    CLEANER.register(this, share);
                }
                if (!take(share, beyond)) {
                    String why = "calls in flight hold " + (outstanding() >> 10) + " KiB of arrays not received yet, the"
                            + " most all calls together may (macs.serial.globalSlack " + (globalSlack() >> 10)
                            + " KiB): this call's " + (beyond >> 10) + " KiB are refused; try again";
                    long t = System.nanoTime();
                    long last = LAST_WARNING.get();
                    if (t - last > 1_000_000_000L && LAST_WARNING.compareAndSet(last, t)) {
                        System.getLogger(SerialFilter.class.getName()).log(System.Logger.Level.WARNING,
                                "refused a stream: " + why + " (logged at most once a second)");
                    }
                    throw new IllegalStateException(why);
                }
            }
            if (c == null) {
                return Status.UNDECIDED;
            }
            if (stubs != null && isStub(c)) {
                if (Proxy.isProxyClass(c) && info.depth() == 1 && stubs.admitsProxy(c)) {
                    topLevelStubAdmitted = true;
                } else if (!(topLevelStubAdmitted && info.depth() <= 3 && !Proxy.isProxyClass(c))) {
                    return Status.REJECTED;
                }
            } else if (info.depth() == 1) {
                topLevelStubAdmitted = false;
            }
            return INSTANCE.admits(c) ? Status.ALLOWED : Status.REJECTED;
        }

        /** The heap bytes an array element takes (a reference as a compressed pointer: 4). */
        private static long elementBytes(Class<?> component) {
            if (component == null) {
                return 0;
            }
            if (component == long.class || component == double.class) {
                return 8;
            }
            if (component == int.class || component == float.class || !component.isPrimitive()) {
                return 4;
            }
            if (component == short.class || component == char.class) {
                return 2;
            }
            return 1;
        }

        @Override
        public String toString() {
            return "SerialFilter.StreamFilter[" + (stubs == null ? "any stubs" : stubs) + ", at most " + maxBytes
                    + " bytes]";
        }
    }

    /**
     * Installs the filter JVM-wide as the serial filter factory. Must run before the first
     * ObjectInputStream of the JVM is made (ModuleManager does it first thing); calling it again,
     * or after the factory was installed by {@code -Djdk.serialFilterFactory}, does nothing.
     *
     * @throws IllegalStateException if another factory was installed or streams were made before
     */
    public static synchronized void install() {
        BinaryOperator<ObjectInputFilter> current = ObjectInputFilter.Config.getSerialFilterFactory();
        if (current instanceof Factory) {
            return;
        }
        ObjectInputFilter.Config.setSerialFilterFactory(new Factory());
    }

    /** Whether this filter is the JVM's filter factory. */
    public static boolean isInstalled() {
        return ObjectInputFilter.Config.getSerialFilterFactory() instanceof Factory;
    }

    /**
     * The filter factory: every stream gets a fresh {@link StreamFilter}, merged with the JVM-wide
     * filter (jdk.serialFilter) or the stream-specific filter the stream's owner sets; a module's
     * export filter ({@link StubPolicy}) sets the stream's stub policy.
     */
    public static final class Factory implements BinaryOperator<ObjectInputFilter> {
        @Override
        public ObjectInputFilter apply(ObjectInputFilter current, ObjectInputFilter requested) {
            if (requested == null) {
                // at stream construction: the JVM-wide filter, if any, is passed as requested
                return current == null ? forStream() : new Both(forStream(), current);
            }
            if (requested instanceof StreamFilter) {
                return requested;
            }
            StreamFilter mine = current instanceof StreamFilter s ? s
                    : current instanceof Both b ? b.mine() : forStream();
            if (requested instanceof StubPolicy policy) {
                return current instanceof Both b ? new Both(mine.withStubs(policy), b.other()) : mine.withStubs(policy);
            }
            if (requested == INSTANCE) {
                return mine;
            }
            // a class must pass this filter and the requested one (the registry's own, say)
            return new Both(mine, requested);
        }
    }

    private record Both(StreamFilter mine, ObjectInputFilter other) implements ObjectInputFilter {
        @Override
        public Status checkInput(FilterInfo info) {
            Status m = mine.checkInput(info);
            if (m == Status.REJECTED) {
                return m;
            }
            Status theirs = other.checkInput(info);
            if (theirs == Status.REJECTED) {
                return theirs;
            }
            return m == Status.ALLOWED || theirs == Status.ALLOWED ? Status.ALLOWED : Status.UNDECIDED;
        }
    }

}
