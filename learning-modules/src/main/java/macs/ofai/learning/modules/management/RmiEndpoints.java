package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.ObjectInputFilter;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketException;
import java.net.UnknownHostException;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.LocateRegistry;
import java.rmi.registry.Registry;
import java.rmi.server.RMIClientSocketFactory;
import java.rmi.server.RMIServerSocketFactory;
import java.rmi.server.UnicastRemoteObject;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterType;

import macs.ofai.tools.SerialFilter;

/**
 * Where the modules meet (spec 3.2, DESIGN.md section 9): registry addresses ({@code host} or
 * {@code host:port}), module URLs ({@code //host[:port]/ID} as in the spec's configs), starting a
 * registry bound to its host, exporting a module bound to its host, and lookups.
 *
 * <p>A host without a port means the port of system property {@code macs.rmi.registryPort}, or
 * 1099 where it is not set; the property lets tests and several installations run side by side
 * with unchanged config files.
 *
 * <p>Transport (DESIGN.md section 9, security model): in a JVM that has {@linkplain
 * DeploymentTls#install installed} the deployment's TLS, every registry it starts, every object it
 * exports and every registry it looks up speaks TLS 1.3 with mutual authentication ({@link
 * TlsRmiServerSocketFactory}, {@link TlsRmiClientSocketFactory}); in any other JVM, plain RMI (which
 * ModuleManager allows only on loopback, or by the logged opt-out).
 */
public final class RmiEndpoints {

    /** The system property giving the registry port of addresses without one. */
    public static final String PORT_PROPERTY = "macs.rmi.registryPort";

    private RmiEndpoints() {
    }

    /** The registry port of addresses that name none. */
    public static int defaultRegistryPort() {
        String p = System.getProperty(PORT_PROPERTY);
        if (p == null || p.isBlank()) {
            return Registry.REGISTRY_PORT;
        }
        try {
            int port = Integer.parseInt(p.strip());
            if (port < 1 || port > 65535) {
                throw new NumberFormatException();
            }
            return port;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("system property " + PORT_PROPERTY + ": '" + p
                    + "' is not a port number");
        }
    }

    /** A registry's host and port. */
    public record RegistryAddress(String host, int port) {
        /**
         * Parses {@code host}, {@code host:port} or {@code [v6 address]:port}.
         *
         * @throws IllegalArgumentException for an empty host or a bad port
         */
        public static RegistryAddress parse(String text) {
            return parse(text, -1);
        }

        /**
         * Parses as {@link #parse(String)}; an address without a port takes {@code defaultPort}
         * (the property's where that is negative).
         */
        public static RegistryAddress parse(String text, int defaultPort) {
            String s = text == null ? "" : text.strip();
            String host = s;
            int port = -1;
            if (s.startsWith("[")) {
                int close = s.indexOf(']');
                if (close < 0) {
                    throw new IllegalArgumentException("'" + s + "' is not a host: unclosed [");
                }
                host = s.substring(1, close);
                String rest = s.substring(close + 1);
                if (rest.startsWith(":")) {
                    port = parsePort(rest.substring(1), s);
                } else if (!rest.isEmpty()) {
                    throw new IllegalArgumentException("'" + s + "' is not a host[:port]");
                }
            } else if (s.indexOf(':') >= 0 && s.indexOf(':') == s.lastIndexOf(':')) {
                host = s.substring(0, s.indexOf(':'));
                port = parsePort(s.substring(s.indexOf(':') + 1), s);
            }
            if (host.isEmpty() || host.chars().anyMatch(Character::isWhitespace) || host.contains("/")) {
                throw new IllegalArgumentException("'" + s + "' is not a host[:port]");
            }
            return new RegistryAddress(host, port >= 0 ? port : defaultPort > 0 ? defaultPort : defaultRegistryPort());
        }

        @Override
        public String toString() {
            return (host.contains(":") ? "[" + host + "]" : host) + ":" + port;
        }
    }

    private static int parsePort(String p, String whole) {
        try {
            int port = Integer.parseInt(p);
            if (port >= 1 && port <= 65535) {
                return port;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new IllegalArgumentException("'" + whole + "': '" + p + "' is not a port number");
    }

    /** A module's address: the registry it is bound at and its ID there. */
    public record ModuleURL(RegistryAddress registry, String id) {
        /**
         * Parses {@code //host[:port]/ID} (also with a leading {@code rmi:}); the ID may contain
         * spaces but no '/'.
         *
         * @throws IllegalArgumentException for anything else
         */
        public static ModuleURL parse(String text) {
            String s = text == null ? "" : text.strip();
            if (s.startsWith("rmi:")) {
                s = s.substring(4);
            }
            if (!s.startsWith("//")) {
                throw new IllegalArgumentException("'" + text + "' is not a module URL //host[:port]/ID");
            }
            int slash = s.indexOf('/', 2);
            if (slash < 0 || slash == s.length() - 1 || s.indexOf('/', slash + 1) >= 0) {
                throw new IllegalArgumentException("'" + text + "' is not a module URL //host[:port]/ID");
            }
            return new ModuleURL(RegistryAddress.parse(s.substring(2, slash)), s.substring(slash + 1));
        }

        /** Returns a declaration of parameter {@code name} holding one module URL. */
        public static Parameter<ModuleURL> parameter(String name) {
            return Parameter.of(name, new ParameterType<>("module URL //host[:port]/ID", (text, n, source) -> {
                try {
                    return parse(text);
                } catch (IllegalArgumentException e) {
                    throw source.error(n, e.getMessage(), e);
                }
            }, ModuleURL::toString));
        }

        /**
         * Returns a declaration of parameter {@code name} holding one or more module URLs,
         * separated by commas or white space (IDs with spaces need a parameter of one URL).
         */
        public static Parameter<List<ModuleURL>> listParameter(String name) {
            return Parameter.of(name, new ParameterType<>("module URLs //host[:port]/ID, comma- or space-separated",
                    (text, n, source) -> {
                        List<ModuleURL> out = new ArrayList<>();
                        for (String u : text.split("[,\\s]+")) {
                            if (!u.isEmpty()) {
                                try {
                                    out.add(parse(u));
                                } catch (IllegalArgumentException e) {
                                    throw source.error(n, e.getMessage(), e);
                                }
                            }
                        }
                        if (out.isEmpty()) {
                            throw source.error(n, "names no module URL //host[:port]/ID");
                        }
                        return List.copyOf(out);
                    }, v -> String.join(" ", v.stream().map(ModuleURL::toString).toList())));
        }

        /**
         * Looks the module up.
         *
         * @throws RemoteException if the registry cannot be reached; where this JVM speaks plain
         *                         RMI to a host that is not loopback, the message says that the
         *                         registry there may speak TLS
         */
        public Remote lookup() throws RemoteException, NotBoundException {
            try {
                return registryAt(registry).lookup(id);
            } catch (java.rmi.ConnectIOException | java.rmi.UnmarshalException e) {
                if (DeploymentTls.installed().isEmpty() && !isLoopback(registry.host())) {
                    throw new java.rmi.ConnectIOException("//" + registry + "/" + id + ": " + e.getMessage()
                            + " (this JVM speaks plain RMI; a registry on another host speaks TLS: give this JVM"
                            + " the deployment's TLS settings)", e);
                }
                throw e;
            }
        }

        /** Looks the module up as {@code type}. */
        public <T extends Remote> T lookup(Class<T> type) throws RemoteException, NotBoundException {
            Remote r = lookup();
            if (!type.isInstance(r)) {
                throw new RemoteException("//" + registry + "/" + id + " is not a " + type.getSimpleName()
                        + " (its interfaces: " + java.util.Arrays.toString(r.getClass().getInterfaces()) + ")");
            }
            return type.cast(r);
        }

        @Override
        public String toString() {
            return "//" + registry + "/" + id;
        }
    }

    /**
     * Makes every plain RMI connection of this JVM reach loopback addresses only: for a JVM that
     * serves on loopback (no TLS, no {@code PlainRmiOnNetwork}). A stub passed in a call (the
     * {@code ApplicationSpacesModuleInterface} of {@code partition}) names the host its calls go
     * to; without this, a caller could make a loopback-only module open connections to any address.
     * Stubs with a socket factory of their own (the deployment's TLS, which authenticates the
     * server) are not affected. Does nothing where it was done before in this JVM.
     *
     * @throws IllegalStateException where another RMI socket factory was installed
     */
    public static synchronized void loopbackOnlyCalls() {
        java.rmi.server.RMISocketFactory current = java.rmi.server.RMISocketFactory.getSocketFactory();
        if (current instanceof LoopbackOnlySocketFactory) {
            return;
        }
        if (current != null) {
            throw new IllegalStateException("another RMI socket factory is installed: " + current);
        }
        try {
            java.rmi.server.RMISocketFactory.setSocketFactory(new LoopbackOnlySocketFactory());
        } catch (IOException e) {
            throw new IllegalStateException("cannot install the loopback-only RMI socket factory: " + e, e);
        }
    }

    /** RMI's default sockets, connecting to loopback addresses only. */
    static final class LoopbackOnlySocketFactory extends java.rmi.server.RMISocketFactory {
        @Override
        public Socket createSocket(String host, int port) throws IOException {
            InetAddress a = InetAddress.getByName(host);
            if (!a.isLoopbackAddress()) {
                throw new java.net.ConnectException("refused to connect to " + host + ":" + port + ": this module serves"
                        + " plain RMI on loopback and calls loopback endpoints only (a stub passed to it named that"
                        + " address)");
            }
            return new Socket(a, port);
        }

        @Override
        public ServerSocket createServerSocket(int port) throws IOException {
            return new ServerSocket(port);
        }
    }

    /**
     * A server socket factory that binds to one address (loopback by default). On a loopback
     * address it serves only connections of this process's user ({@link LocalPeers}).
     */
    public record BoundServerSocketFactory(String bindAddress) implements RMIServerSocketFactory {
        @Override
        public ServerSocket createServerSocket(int port) throws IOException {
            InetAddress a = bindAddress == null ? null : InetAddress.getByName(bindAddress);
            if (a != null && a.isLoopbackAddress()) {
                return LocalPeers.sameUser(a, port, 128);
            }
            ServerSocket s = new ServerSocket();
            s.setReuseAddress(true);
            s.bind(a == null ? new InetSocketAddress(port) : new InetSocketAddress(a, port), 128);
            return s;
        }
    }

    /** A client socket factory with a connect timeout, for probing a registry that may not answer. */
    private record TimeoutClientSocketFactory(int timeoutMillis) implements RMIClientSocketFactory {
        @Override
        public Socket createSocket(String host, int port) throws IOException {
            Socket s = new Socket();
            s.connect(new InetSocketAddress(host, port), timeoutMillis);
            s.setSoTimeout(timeoutMillis);
            return s;
        }
    }

    /** Whether {@code host} is a loopback address (an unknown host is not). */
    public static boolean isLoopback(String host) {
        try {
            return InetAddress.getByName(host).isLoopbackAddress();
        } catch (UnknownHostException e) {
            return false;
        }
    }

    /** Whether {@code host} names this machine (loopback or one of its interfaces). */
    public static boolean isLocal(String host) throws UnknownHostException {
        InetAddress a = InetAddress.getByName(host);
        if (a.isLoopbackAddress() || a.isAnyLocalAddress()) {
            return true;
        }
        try {
            return NetworkInterface.getByInetAddress(a) != null;
        } catch (SocketException e) {
            return false;
        }
    }

    /**
     * The registry at {@code address} (a stub; nothing is contacted yet), reached over TLS where
     * this JVM speaks it.
     */
    public static Registry registryAt(RegistryAddress address) throws RemoteException {
        if (DeploymentTls.installed().isPresent()) {
            return LocateRegistry.getRegistry(address.host(), address.port(), new TlsRmiClientSocketFactory());
        }
        return LocateRegistry.getRegistry(address.host(), address.port());
    }

    /**
     * Whether a registry answers at {@code address} within {@code timeoutMillis} (over TLS where
     * this JVM speaks it).
     */
    public static boolean registryAnswers(RegistryAddress address, int timeoutMillis) {
        RMIClientSocketFactory csf = DeploymentTls.installed().isPresent()
                ? new TlsRmiClientSocketFactory(timeoutMillis) : new TimeoutClientSocketFactory(timeoutMillis);
        try {
            LocateRegistry.getRegistry(address.host(), address.port(), csf).list();
            return true;
        } catch (RemoteException e) {
            return false;
        }
    }

    /**
     * The registry at {@code address}: the one running there, or, where none runs and the host is
     * local, a new one in this JVM bound to that host's address only.
     *
     * @throws RemoteException if none runs and the host is not local, or it cannot be started
     */
    public static Registry ensureRegistry(RegistryAddress address) throws RemoteException {
        if (registryAnswers(address, 3000)) {
            return registryAt(address);
        }
        boolean local;
        try {
            local = isLocal(address.host());
        } catch (UnknownHostException e) {
            throw new RemoteException("RegistryHost " + address.host() + " is unknown", e);
        }
        if (!local) {
            throw new RemoteException("no RMI registry answers at " + address
                    + " and that host is not this machine, so none can be started there");
        }
        try {
            return createRegistry(address);
        } catch (RemoteException e) {
            // another module may have started one at the same moment: use it if it answers now
            if (registryAnswers(address, 3000)) {
                return registryAt(address);
            }
            throw e;
        }
    }

    /**
     * Starts a registry in this JVM at {@code address}, bound to that address only, speaking TLS
     * where this JVM does.
     */
    public static Registry createRegistry(RegistryAddress address) throws RemoteException {
        Optional<DeploymentTls> tls = DeploymentTls.installed();
        if (tls.isPresent()) {
            return LocateRegistry.createRegistry(address.port(), new TlsRmiClientSocketFactory(),
                    new TlsRmiServerSocketFactory(tls.get(), address.host()));
        }
        return LocateRegistry.createRegistry(address.port(), null, new BoundServerSocketFactory(address.host()));
    }

    /**
     * Exports {@code module} on an anonymous port bound to the address of {@code registryHost}
     * where that is this machine (to every address otherwise, as a module bound at another
     * host's registry must be reachable from there); over TLS where this JVM speaks it. Its
     * incoming calls are read through {@link SerialFilter#forExportOf}: a remote stub is accepted
     * only where one of its remote interfaces takes one.
     */
    public static Remote export(Remote module, String registryHost) throws RemoteException {
        String bind;
        try {
            bind = isLocal(registryHost) ? registryHost : null;
        } catch (UnknownHostException e) {
            throw new RemoteException("RegistryHost " + registryHost + " is unknown", e);
        }
        ObjectInputFilter filter = SerialFilter.forExportOf(module);
        Optional<DeploymentTls> tls = DeploymentTls.installed();
        if (tls.isPresent()) {
            return UnicastRemoteObject.exportObject(module, 0, new TlsRmiClientSocketFactory(),
                    new TlsRmiServerSocketFactory(tls.get(), bind), filter);
        }
        return UnicastRemoteObject.exportObject(module, 0, null, new BoundServerSocketFactory(bind), filter);
    }
}
