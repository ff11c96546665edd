package macs.ofai.learning.modules.management;

import java.io.BufferedReader;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.rmi.NoSuchObjectException;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.io.OutOfMemoryReport;
import macs.ofai.tools.AdmittedClasses;
import macs.ofai.tools.ModuleParameters;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.ParameterSchema;
import macs.ofai.tools.SerialFilter;

/**
 * Creates, registers and stops one module of the learning architecture from its LAModule config
 * file (spec 3.2):
 *
 * <pre>
 * ModuleManager [-r|-c] &lt;config.xml&gt;
 * ModuleManager --registry &lt;host[:port]&gt; [--tls &lt;host folder&gt; | --plain-rmi-on-network]
 * </pre>
 *
 * <ul>
 * <li>{@code -r} (read test) reads the file, validates it against {@code dtd/moduleConfig.dtd},
 * checks that Type is an admitted module class (a {@link Remote} with a public
 * {@code (ParameterProvider)} constructor), that the parameters fit the class's
 * {@code PARAMETERS} schema where it declares one, and that RegistryHost is a known host; then exits.</li>
 * <li>{@code -c} (create test) does the same, checks that a registry answers at RegistryHost or
 * can be started there, creates the module, releases it without saving, and exits.</li>
 * <li>Without an option it creates the module, starts an RMI registry where none runs at a local
 * RegistryHost, exports the module bound to RegistryHost's address, binds it under its ID, and
 * on ENTER or SIGTERM unbinds it, unexports it and calls its {@code stopModule()}.</li>
 * <li>{@code --registry} only runs a registry (bound to that host) until ENTER or SIGTERM; on an
 * address that is not loopback it speaks TLS with the key store, trust store, password and deny
 * list of a host folder made by {@link DeploymentCertificates} ({@code --tls}), or plain RMI with
 * a warning ({@code --plain-rmi-on-network}, for a closed lab network).</li>
 * </ul>
 *
 * <p>Transport: a config that names the TLS parameters ({@link ModuleParameters#TLS_KEY_STORE} and
 * the others) makes every endpoint of the JVM speak TLS 1.3 with mutual authentication; a config
 * without them runs plain RMI, which is allowed only where RegistryHost is a loopback address, or
 * with {@link ModuleParameters#PLAIN_RMI_ON_NETWORK} (a warning at every start). A non-loopback
 * RegistryHost without either is a config error naming the file, the line and the parameter.
 *
 * <p>Exit status: 0 success, 1 a config error (the message names file, line and parameter),
 * 2 wrong usage, 3 a failure at run time (registry unreachable, bind refused).
 * Every JVM it runs in deserialises through {@link SerialFilter}, closes connections that send
 * nothing for {@value #DEFAULT_READ_TIMEOUT_MILLIS} ms (system property
 * {@code sun.rmi.transport.tcp.readTimeout}, which a {@code -D} option overrides), and reports
 * running out of memory in one line naming what it was doing and the heap's limit.
 */
public final class ModuleManager {

    public static final int OK = 0;
    public static final int CONFIG_ERROR = 1;
    public static final int USAGE = 2;
    public static final int RUNTIME_ERROR = 3;

    private static final CommandLine.Option READ_TEST = CommandLine.Option.flag("-r",
            "read test: read the config file and check its parameters, then exit");
    private static final CommandLine.Option CREATE_TEST = CommandLine.Option.flag("-c",
            "create test: create the module as it would run, then exit");
    private static final CommandLine.Option REGISTRY = CommandLine.Option.value("--registry", "<host[:port]>",
            "run an RMI registry only, there").asRequired();
    private static final CommandLine.Option TLS = CommandLine.Option.value("--tls", "<host folder>",
            "the registry over the deployment's TLS (this host's folder made by DeploymentCertificates)");
    private static final CommandLine.Option PLAIN = CommandLine.Option.flag("--plain-rmi-on-network",
            "plain RMI on an address that is not loopback (a closed lab network only)");
    /** The command's two forms, declared once: their parsing and usage come from here. */
    static final CommandLine MODULE = CommandLine.of("ModuleManager", List.of(READ_TEST, CREATE_TEST),
            List.of("<config.xml>")).exclusive(READ_TEST.name(), CREATE_TEST.name());
    static final CommandLine REGISTRY_ONLY = CommandLine.of("ModuleManager", List.of(REGISTRY, TLS, PLAIN), List.of())
            .exclusive(TLS.name(), PLAIN.name());
    private static final String USAGE_TEXT = MODULE.usage("usage: ", "       ") + "\n"
            + REGISTRY_ONLY.usage("       ", "       ") + "\n" + CommandLine.help(List.of(MODULE, REGISTRY_ONLY));

    private ModuleManager() {
    }

    /**
     * The JDK RMI transport's system property: how long (ms) a connection may send nothing before
     * the module closes it and frees what its half-read request holds.
     */
    public static final String READ_TIMEOUT_PROPERTY = "sun.rmi.transport.tcp.readTimeout";

    /** The read timeout of every module's connections where the JVM is not given another: 30 s. */
    public static final long DEFAULT_READ_TIMEOUT_MILLIS = 30_000;

    public static void main(String[] args) {
        // before any RMI class is loaded: the transport reads the property once
        if (System.getProperty(READ_TIMEOUT_PROPERTY) == null) {
            System.setProperty(READ_TIMEOUT_PROPERTY, Long.toString(DEFAULT_READ_TIMEOUT_MILLIS));
        }
        SerialFilter.install();
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
            if (e instanceof OutOfMemoryError) {
                System.err.println("ModuleManager: thread " + t.getName() + ": "
                        + OutOfMemoryReport.message("running " + String.join(" ", args)));
            } else {
                System.err.println("ModuleManager: thread " + t.getName() + " failed: " + e);
            }
        });
        int status;
        try {
            status = run(args, System.in, System.out, System.err);
        } catch (OutOfMemoryError e) {
            System.err.println("ModuleManager: " + OutOfMemoryReport.message("running " + String.join(" ", args)));
            status = RUNTIME_ERROR;
        }
        System.exit(status);
    }

    /**
     * Runs as {@link #main} does and returns the exit status (for a running module: once it has
     * been stopped).
     */
    public static int run(String[] args, InputStream in, PrintStream out, PrintStream err) {
        boolean registry = List.of(args).contains(REGISTRY.name());
        CommandLine.Parsed given;
        try {
            given = (registry ? REGISTRY_ONLY : MODULE).parse(List.of(args));
        } catch (CommandLine.UsageException e) {
            err.println(e.getMessage() + "\n" + USAGE_TEXT);
            return USAGE;
        }
        if (given.help()) {
            out.println(USAGE_TEXT);
            return OK;
        }
        if (registry) {
            return runRegistry(given, in, out, err);
        }
        String mode = given.has(READ_TEST.name()) ? "-r" : given.has(CREATE_TEST.name()) ? "-c" : null;
        String file = given.argument("<config.xml>").orElseThrow();
        Path path = Path.of(file);
        ModuleConfig config;
        Class<? extends Remote> type;
        Optional<DeploymentTls> tls;
        try {
            config = ModuleConfigReader.read(path);
            // started by the supervisor of a host of a deployment: what follows from where it runs
            ModuleConfig read = config;
            config = Placement.ofThisJvm().map(pl -> pl.apply(read)).orElse(read);
            type = checkType(config);
            checkParameters(config, type);
            checkHost(config);
            tls = checkTransport(config, err);
        } catch (ModuleConfigException e) {
            err.println(e.getMessage());
            return CONFIG_ERROR;
        } catch (ParameterException e) {
            err.println(e.getMessage());
            return CONFIG_ERROR;
        } catch (OutOfMemoryError e) {
            err.println(OutOfMemoryReport.message("reading the config file " + path));
            return CONFIG_ERROR;
        }
        if ("-r".equals(mode)) {
            out.println(path + ": OK (read test): " + config.type() + " '" + config.id() + "' at "
                    + config.registryHost() + (tls.isPresent() ? " over TLS as " + subject(tls.get()) : ""));
            return OK;
        }
        try {
            tls.ifPresent(DeploymentTls::install);
            if (tls.isEmpty() && RmiEndpoints.isLoopback(RmiEndpoints.RegistryAddress.parse(config.registryHost()).host())) {
                RmiEndpoints.loopbackOnlyCalls(); // a stub in a call cannot send this module elsewhere
            }
        } catch (IllegalStateException e) {
            err.println(config.file() + ": " + e.getMessage());
            return RUNTIME_ERROR;
        }
        RmiEndpoints.RegistryAddress address = RmiEndpoints.RegistryAddress.parse(config.registryHost());
        try {
            if (!RmiEndpoints.registryAnswers(address, 2000) && !RmiEndpoints.isLocal(address.host())) {
                err.println(config.at(config.registryHostLine()) + "RegistryHost " + config.registryHost()
                        + ": no RMI registry answers at " + address
                        + " and that host is not this machine, so none can be started there");
                return CONFIG_ERROR;
            }
        } catch (UnknownHostException e) {
            err.println(config.at(config.registryHostLine()) + "RegistryHost " + config.registryHost()
                    + " is unknown");
            return CONFIG_ERROR;
        }
        if (System.getProperty("java.rmi.server.hostname") == null) {
            System.setProperty("java.rmi.server.hostname", address.host());
        }
        admitPackages(config);
        Remote module;
        try {
            module = create(config, type);
        } catch (ModuleConfigException e) {
            err.println(e.getMessage());
            return CONFIG_ERROR;
        } catch (OutOfMemoryError e) {
            err.println(config.at(config.typeLine()) + OutOfMemoryReport.message("creating " + config.type() + " '"
                    + config.id() + "' (reading what its parameters name)"));
            return RUNTIME_ERROR;
        }
        if ("-c".equals(mode)) {
            release(module, err);
            out.println(path + ": OK (create test): created " + config.type() + " '" + config.id() + "'");
            return OK;
        }
        return serve(config, address, module, in, out, err);
    }

    private static void admitPackages(ModuleConfig config) {
        for (String prefix : AdmittedClasses.admittedPrefixes(config.parameters())) {
            if (!prefix.equals("macs.ofai.")) {
                SerialFilter.INSTANCE.admitPackage(prefix.substring(0, prefix.length() - 1));
            }
        }
    }

    /**
     * Decides how the module's endpoints talk (DESIGN.md section 9, security model): TLS where the
     * config names the TLS parameters (their stores loaded and checked now); plain RMI where
     * RegistryHost is a loopback address; plain RMI on another address only with {@code
     * PlainRmiOnNetwork} true, which prints a warning on {@code err} at every start.
     *
     * @return the loaded TLS, or empty for plain RMI
     * @throws ModuleConfigException naming file, line and parameter: TLS parameters incomplete or
     *                               unusable, or a non-loopback RegistryHost without TLS or opt-out
     */
    static Optional<DeploymentTls> checkTransport(ModuleConfig config, PrintStream err) throws ModuleConfigException {
        ParameterProvider p = config.parameters();
        Optional<TlsSettings> settings;
        boolean plainOnNetwork;
        try {
            settings = TlsSettings.fromParameters(p);
            plainOnNetwork = ModuleParameters.PLAIN_RMI_ON_NETWORK.get(p);
        } catch (ParameterException e) {
            throw new ModuleConfigException(e.getMessage(), e);
        }
        if (settings.isPresent()) {
            if (plainOnNetwork) {
                throw new ModuleConfigException(p.error(ModuleParameters.PLAIN_RMI_ON_NETWORK.name(), "is true, and the"
                        + " config names TLS settings (" + ModuleParameters.TLS_KEY_STORE.name() + "): give one or the other")
                        .getMessage());
            }
            try {
                return Optional.of(DeploymentTls.load(settings.get()));
            } catch (TlsSetupException e) {
                throw new ModuleConfigException(e.getMessage(), e);
            }
        }
        String host = RmiEndpoints.RegistryAddress.parse(config.registryHost()).host();
        if (RmiEndpoints.isLoopback(host)) {
            return Optional.empty();
        }
        if (plainOnNetwork) {
            err.println("WARNING: " + config.at(p.lineOf(ModuleParameters.PLAIN_RMI_ON_NETWORK.name())) + "parameter "
                    + ModuleParameters.PLAIN_RMI_ON_NETWORK.name() + " is true: '" + config.id() + "' runs plain RMI without"
                    + " TLS on " + host + "; anyone who can reach it can list the registry, stop modules, add and"
                    + " read data. Use this on a closed lab network only.");
            err.flush();
            return Optional.empty();
        }
        throw new ModuleConfigException(config.at(config.registryHostLine()) + "RegistryHost " + config.registryHost()
                + " is not a loopback address, and plain RMI there would let anyone who can reach it in: parameter "
                + ModuleParameters.TLS_KEY_STORE.name() + " is missing (with " + ModuleParameters.TLS_TRUST_STORE.name() + " and "
                + ModuleParameters.TLS_PASSWORD_FILE.name() + " or " + ModuleParameters.TLS_PASSWORD_ENV.name()
                + "; DeploymentCertificates makes them), or set " + ModuleParameters.PLAIN_RMI_ON_NETWORK.name()
                + " to true on a closed lab network");
    }

    private static String subject(DeploymentTls tls) {
        return tls.certificate().getSubjectX500Principal().getName();
    }

    /** The module class named by Type: admitted, a Remote, with a (ParameterProvider) constructor. */
    static Class<? extends Remote> checkType(ModuleConfig config) throws ModuleConfigException {
        String where = config.at(config.typeLine()) + "Type " + config.type() + ": ";
        String name = config.type();
        if (!name.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
            throw new ModuleConfigException(where + "not a class name");
        }
        boolean admitted;
        try {
            admitted = AdmittedClasses.isAdmitted(name, config.parameters());
        } catch (ParameterException e) {
            throw new ModuleConfigException(e.getMessage(), e);
        }
        if (!admitted) {
            throw new ModuleConfigException(where + "outside the project's packages (macs.ofai) and those the"
                    + " config admits with parameter " + ModuleParameters.ADMITTED_PACKAGES);
        }
        Class<?> c;
        try {
            c = Class.forName(name, false, ModuleManager.class.getClassLoader());
        } catch (ClassNotFoundException | LinkageError e) {
            throw new ModuleConfigException(where + "unknown class", e);
        }
        if (!Remote.class.isAssignableFrom(c)) {
            throw new ModuleConfigException(where + "does not implement java.rmi.Remote");
        }
        if (c.isInterface() || Modifier.isAbstract(c.getModifiers()) || !Modifier.isPublic(c.getModifiers())) {
            throw new ModuleConfigException(where + "is not a public concrete class");
        }
        try {
            c.getConstructor(ParameterProvider.class);
        } catch (NoSuchMethodException e) {
            throw new ModuleConfigException(where + "has no public constructor (macs.ofai.tools.ParameterProvider)");
        }
        return c.asSubclass(Remote.class);
    }

    /** Checks the parameters against the class's PARAMETERS schema, where it declares one. */
    static void checkParameters(ModuleConfig config, Class<?> type) throws ModuleConfigException {
        ParameterSchema schema;
        try {
            var f = type.getField("PARAMETERS");
            if (!Modifier.isStatic(f.getModifiers()) || f.getType() != ParameterSchema.class) {
                return;
            }
            schema = (ParameterSchema) f.get(null);
        } catch (NoSuchFieldException e) {
            return; // a module without a declared schema checks its parameters when created
        } catch (IllegalAccessException | ExceptionInInitializerError e) {
            throw new ModuleConfigException(config.at(config.typeLine()) + "Type " + config.type()
                    + ": its PARAMETERS cannot be read: " + e, e);
        }
        schema.check(config.parameters());
    }

    /** RegistryHost must be host[:port] of a known host. */
    static void checkHost(ModuleConfig config) throws ModuleConfigException {
        String where = config.at(config.registryHostLine()) + "RegistryHost " + config.registryHost() + ": ";
        RmiEndpoints.RegistryAddress a;
        try {
            a = RmiEndpoints.RegistryAddress.parse(config.registryHost());
        } catch (IllegalArgumentException e) {
            throw new ModuleConfigException(where + e.getMessage(), e);
        }
        try {
            InetAddress.getByName(a.host());
        } catch (UnknownHostException e) {
            throw new ModuleConfigException(where + "unknown host (unreachable)", e);
        }
    }

    static Remote create(ModuleConfig config, Class<? extends Remote> type) throws ModuleConfigException {
        try {
            Constructor<? extends Remote> c = type.getConstructor(ParameterProvider.class);
            return c.newInstance(config.parameters());
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof ParameterException) {
                throw new ModuleConfigException(cause.getMessage(), cause);
            }
            throw new ModuleConfigException(config.at(config.typeLine()) + "creating " + config.type() + " '"
                    + config.id() + "' failed: " + cause, cause);
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new ModuleConfigException(config.at(config.typeLine()) + "creating " + config.type()
                    + " failed: " + e, e);
        }
    }

    /** Releases a module made for a create test: close() if it has one (no saving). */
    private static void release(Remote module, PrintStream err) {
        if (module instanceof AutoCloseable c) {
            try {
                c.close();
            } catch (Exception e) {
                err.println("releasing the module failed: " + e);
            }
        }
    }

    /** Calls the module's optional public void stopModule(). */
    static void stopModule(Remote module) throws Exception {
        Method m;
        try {
            m = module.getClass().getMethod("stopModule");
        } catch (NoSuchMethodException e) {
            if (module instanceof AutoCloseable c) {
                c.close();
            }
            return;
        }
        try {
            m.invoke(module);
        } catch (InvocationTargetException e) {
            if (e.getCause() instanceof Exception x) {
                throw x;
            }
            throw e;
        }
    }

    private static int serve(ModuleConfig config, RmiEndpoints.RegistryAddress address, Remote module,
            InputStream in, PrintStream out, PrintStream err) {
        Registry registry;
        try {
            registry = RmiEndpoints.ensureRegistry(address);
            RmiEndpoints.export(module, address.host());
        } catch (RemoteException e) {
            err.println(config.at(config.registryHostLine()) + "RegistryHost " + config.registryHost() + ": "
                    + e.getMessage());
            release(module, err);
            return RUNTIME_ERROR;
        }
        try {
            registry.rebind(config.id(), module);
        } catch (RemoteException e) {
            err.println(config.at(config.idLine()) + "cannot bind '" + config.id() + "' at " + address + ": " + e);
            unexport(module);
            release(module, err);
            return RUNTIME_ERROR;
        }
        AtomicBoolean stopped = new AtomicBoolean();
        CountDownLatch done = new CountDownLatch(1);
        int[] status = {OK};
        Runnable stop = () -> {
            if (!stopped.compareAndSet(false, true)) {
                return;
            }
            try {
                registry.unbind(config.id());
            } catch (NotBoundException | RemoteException e) {
                err.println("unbinding '" + config.id() + "' failed: " + e);
            }
            unexport(module);
            try {
                stopModule(module);
                out.println("stopped //" + address + "/" + config.id());
            } catch (Exception e) {
                err.println(config.file() + ": stopModule of '" + config.id() + "' failed: " + e);
                status[0] = RUNTIME_ERROR;
            }
            out.flush();
            done.countDown();
        };
        Thread hook = new Thread(stop, "ModuleManager-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        out.println("bound //" + address + "/" + config.id() + " (" + config.type() + ") "
                + DeploymentTls.installed().map(t -> "over TLS 1.3 as " + subject(t)).orElse("over plain RMI")
                + "; press ENTER to stop");
        out.flush();
        waitForEnter(in);
        stop.run();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // already shutting down: the hook runs (and returns at once)
        }
        return status[0];
    }

    /** Blocks until a line is read; where input ends (no console), until the JVM is told to stop. */
    private static void waitForEnter(InputStream in) {
        try {
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            if (r.readLine() != null) {
                return;
            }
        } catch (java.io.IOException e) {
            // no usable console: wait for SIGTERM
        }
        try {
            new CountDownLatch(1).await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static void unexport(Remote module) {
        try {
            UnicastRemoteObject.unexportObject(module, true);
        } catch (NoSuchObjectException e) {
            // not exported
        }
    }

    private static int runRegistry(CommandLine.Parsed given, InputStream in, PrintStream out, PrintStream err) {
        String hostPort = given.value(REGISTRY.name()).orElseThrow();
        Optional<DeploymentTls> tls = Optional.empty();
        boolean plainOnNetwork = given.has(PLAIN.name());
        if (given.has(TLS.name())) {
            String folder = given.value(TLS.name()).orElseThrow();
            try {
                tls = Optional.of(DeploymentTls.load(TlsSettings.fromFolder(Path.of(folder))));
            } catch (TlsSetupException e) {
                err.println("--tls " + folder + ": " + e.getMessage());
                return CONFIG_ERROR;
            }
        }
        RmiEndpoints.RegistryAddress address;
        try {
            address = RmiEndpoints.RegistryAddress.parse(hostPort);
            if (tls.isEmpty() && !plainOnNetwork && !RmiEndpoints.isLoopback(address.host())) {
                err.println("--registry " + hostPort + ": not a loopback address, and plain RMI there would let anyone"
                        + " who can reach it in: give --tls <host folder> (DeploymentCertificates makes one), or"
                        + " --plain-rmi-on-network on a closed lab network");
                return USAGE;
            }
            if (!RmiEndpoints.isLocal(address.host())) {
                err.println(hostPort + ": not a host of this machine; a registry can only run here");
                return USAGE;
            }
        } catch (IllegalArgumentException | UnknownHostException e) {
            err.println(hostPort + ": " + e.getMessage());
            return USAGE;
        }
        if (tls.isEmpty() && !RmiEndpoints.isLoopback(address.host())) {
            err.println("WARNING: --plain-rmi-on-network: the registry at " + address + " runs plain RMI without TLS;"
                    + " anyone who can reach it can list and use it. Use this on a closed lab network only.");
        }
        if (System.getProperty("java.rmi.server.hostname") == null) {
            System.setProperty("java.rmi.server.hostname", address.host());
        }
        try {
            tls.ifPresent(DeploymentTls::install);
            if (tls.isEmpty() && RmiEndpoints.isLoopback(address.host())) {
                RmiEndpoints.loopbackOnlyCalls();
            }
        } catch (IllegalStateException e) {
            err.println(e.getMessage());
            return RUNTIME_ERROR;
        }
        Registry registry;
        try {
            registry = RmiEndpoints.createRegistry(address);
        } catch (RemoteException e) {
            err.println("cannot start a registry at " + address + ": " + e.getMessage());
            return RUNTIME_ERROR;
        }
        out.println("registry running at " + address + (tls.isPresent() ? " over TLS 1.3" : " over plain RMI")
                + "; press ENTER to stop");
        out.flush();
        Runtime.getRuntime().addShutdownHook(new Thread(() -> unexport(registry)));
        waitForEnter(in);
        unexport(registry);
        out.println("registry at " + address + " stopped");
        return OK;
    }
}
