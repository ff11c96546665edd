package macs.ofai.learning.io;

/**
 * The one-line report of an {@link OutOfMemoryError} met while reading or learning: what was being
 * done (the input named), the heap's limit and how to raise it — instead of a stack trace that
 * names no file.
 */
public final class OutOfMemoryReport {
    private OutOfMemoryReport() {
    }

    /**
     * "out of memory while {@code doing}: the Java heap is limited to 256 MiB (-Xmx256m); …".
     *
     * @param doing what was being done, naming the input ("reading /data/demo", "partitioning
     *              ApplicationSpace 'lift' of /data/demo")
     */
    public static String message(String doing) {
        long max = Runtime.getRuntime().maxMemory();
        return "out of memory while " + doing + ": the Java heap is limited to " + mebibytes(max)
                + " MiB (the JVM option -Xmx sets it); run the JVM with a larger -Xmx (e.g. -Xmx" + suggest(max)
                + " in JAVA_OPTS for bin/PartitioningModule, in MACS_JAVA_OPTS for bin/ModuleManager), or give it less"
                + " data at once";
    }

    private static long mebibytes(long bytes) {
        return bytes == Long.MAX_VALUE ? -1 : bytes >> 20;
    }

    private static String suggest(long max) {
        long next = Math.max(1L << 30, Long.highestOneBit(Math.max(1, max)) << 2);
        return next >= 1L << 30 ? (next >> 30) + "g" : (next >> 20) + "m";
    }
}
