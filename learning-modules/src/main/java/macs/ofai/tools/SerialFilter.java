package macs.ofai.tools;

import java.io.ObjectInputFilter;
import java.lang.reflect.Proxy;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BinaryOperator;

/**
 * The deserialisation filter every RMI endpoint of the learning architecture runs with (DESIGN.md
 * section 9): it admits the project's classes ({@code macs.ofai.*}), the JDK's plain value types
 * (boxed primitives, String, enums and records of admitted packages, java.util collections,
 * java.time), what RMI itself needs to pass stubs and exceptions (java.rmi.*, the JDK's remote
 * reference classes, dynamic proxies whose interfaces are all admitted), arrays of admitted types,
 * and the packages a config explicitly admits ({@link #admitPackage}). Everything else is
 * REJECTED before it is instantiated, at any depth of the graph.
 *
 * <p>Installed JVM-wide as a filter <em>factory</em> ({@link #install()}), so that it also applies
 * where RMI sets a stream-specific filter of its own (the registry's and DGC's built-in filters):
 * the factory merges this filter with whatever filter a stream asks for, and a class must pass both.
 * The same can be had with {@code -Djdk.serialFilterFactory=macs.ofai.tools.SerialFilter$Factory}.
 */
public final class SerialFilter implements ObjectInputFilter {

    /** The one instance. */
    public static final SerialFilter INSTANCE = new SerialFilter();

    /** Longest graph, largest array accepted (bounds what a hostile stream can make us allocate). */
    static final long MAX_DEPTH = 64;
    static final long MAX_ARRAY = 50_000_000L;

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

    /** java.util collections and helpers that are plain data (no comparators or handlers run). */
    private static final List<String> JDK_PREFIXES = List.of(
            "java.util.", "java.time.", "java.rmi.");

    /** Known gadget carriers inside java.util that are refused although the package is admitted. */
    private static final Set<String> REFUSED = Set.of(
            "java.util.PriorityQueue", "java.util.concurrent.PriorityBlockingQueue",
            "java.util.TreeMap$Comparator", "java.util.Comparator");

    private final List<String> admittedPackages = new CopyOnWriteArrayList<>(List.of("macs.ofai."));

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
     * Admits the classes of package {@code pkg} and its sub-packages (a config's explicitly
     * admitted package, whose Partitioners etc. cross RMI).
     *
     * @throws IllegalArgumentException for a blank name or one of the JDK's (java., javax., jdk., sun.)
     */
    public void admitPackage(String pkg) {
        String p = pkg.strip();
        if (p.endsWith(".*")) {
            p = p.substring(0, p.length() - 2);
        }
        if (p.isEmpty() || !p.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
            throw new IllegalArgumentException("'" + pkg + "' is not a package name");
        }
        if (p.startsWith("java.") || p.startsWith("javax.") || p.startsWith("jdk.") || p.startsWith("sun.")
                || p.startsWith("com.sun.") || p.equals("java") || p.equals("sun")) {
            throw new IllegalArgumentException("package '" + pkg + "' of the JDK cannot be admitted wholesale");
        }
        String prefix = p + ".";
        if (!admittedPackages.contains(prefix)) {
            admittedPackages.add(prefix);
        }
    }

    /** The admitted package prefixes ("macs.ofai." and those admitted since). */
    public List<String> getAdmittedPackages() {
        return List.copyOf(admittedPackages);
    }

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
     * The filter factory: every stream gets {@link SerialFilter#INSTANCE}, merged with the
     * JVM-wide filter (jdk.serialFilter) or the stream-specific filter the stream's owner sets.
     */
    public static final class Factory implements BinaryOperator<ObjectInputFilter> {
        @Override
        public ObjectInputFilter apply(ObjectInputFilter current, ObjectInputFilter requested) {
            if (requested == null) {
                // at stream construction: the JVM-wide filter, if any, is passed as requested
                return current == null ? INSTANCE : current;
            }
            if (requested == INSTANCE) {
                return INSTANCE;
            }
            // a class must pass this filter and the requested one (the registry's own, say)
            return new Both(requested);
        }
    }

    private record Both(ObjectInputFilter other) implements ObjectInputFilter {
        @Override
        public Status checkInput(FilterInfo info) {
            Status mine = INSTANCE.checkInput(info);
            if (mine == Status.REJECTED) {
                return mine;
            }
            Status theirs = other.checkInput(info);
            if (theirs == Status.REJECTED) {
                return theirs;
            }
            return mine == Status.ALLOWED || theirs == Status.ALLOWED ? Status.ALLOWED : Status.UNDECIDED;
        }
    }
}
