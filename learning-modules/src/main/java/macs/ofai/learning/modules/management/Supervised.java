package macs.ofai.learning.modules.management;

import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.Arrays;

/**
 * Runs a main class as a process of {@code bin/architecture up}: {@code Supervised <main class>
 * [args]}. Where system property {@value #SUPERVISOR} names the supervisor's process ID, the JVM
 * ends (running its shutdown hooks, so a module unbinds and saves as on SIGTERM) when the
 * supervisor is gone, also after a {@code kill -9} of the supervisor: no process of a deployment
 * outlives the command that started it.
 */
public final class Supervised {

    /** The system property naming the supervisor's process ID. */
    public static final String SUPERVISOR = "macs.supervisor.pid";

    private Supervised() {
    }

    public static void main(String[] args) throws Throwable {
        if (args.length < 1) {
            System.err.println("usage: Supervised <main class> [args]");
            System.exit(2);
        }
        String pid = System.getProperty(SUPERVISOR);
        if (pid != null) {
            ProcessHandle.of(Long.parseLong(pid)).ifPresentOrElse(
                    h -> h.onExit().thenRun(() -> {
                        System.err.println("Supervised: the supervisor (process " + pid + ") is gone; stopping");
                        System.exit(143);
                    }),
                    () -> System.exit(143));
        }
        Class<?> c = Class.forName(args[0], true, Supervised.class.getClassLoader());
        Method main = c.getMethod("main", String[].class);
        try {
            main.invoke(null, (Object) Arrays.copyOfRange(args, 1, args.length));
        } catch (InvocationTargetException e) {
            throw e.getCause();
        }
    }
}
