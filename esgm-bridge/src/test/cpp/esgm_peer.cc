// An ESGM written against omniORB, an ORB this project did not write, from the project's idl/
// (through the standardised copy the test makes, see IdlStandardiser). It serves the frames of a
// script file in SimulationScript's text form, all at once, as corbaloc::127.0.0.1:<port>/ESGM.
//
//   esgm_peer <script file> -ORBendPoint giop:tcp:127.0.0.1:<port>
//
// It prints READY when it serves, and runs until killed.

#include <omniORB4/CORBA.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "esgm.hh"

namespace {

struct Stream {
    std::string name;
    std::string entity;
    std::vector<esgm::StampedFrame> frames;
};

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> out;
    std::string::size_type start = 0;
    for (;;) {
        std::string::size_type tab = line.find('\t', start);
        out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
        if (tab == std::string::npos) {
            return out;
        }
        start = tab + 1;
    }
}

esgm::BasicValue parse_value(const std::string& kind, const std::string& text) {
    esgm::BasicValue v;
    if (kind == "b") {
        if (text != "true" && text != "false") {
            throw std::runtime_error("not a boolean: " + text);
        }
        v.bool_value(text == "true");
    } else if (kind == "l") {
        v.long_value(static_cast<CORBA::Long>(std::stol(text)));
    } else if (kind == "L") {
        v.longlong_value(static_cast<CORBA::LongLong>(std::stoll(text)));
    } else if (kind == "d") {
        // strtod reads Java's Double.toString output back to the same double.
        v.double_value(std::strtod(text.c_str(), nullptr));
    } else if (kind == "s") {
        v.string_value(text.c_str());
    } else {
        throw std::runtime_error("unknown value kind " + kind);
    }
    return v;
}

std::vector<Stream> read_script(const char* file) {
    std::ifstream in(file);
    if (!in) {
        throw std::runtime_error(std::string("cannot read ") + file);
    }
    std::vector<Stream> streams;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        n++;
        if (line.empty() || line[0] == '#') {
            continue;
        }
        try {
            std::vector<std::string> f = split_tabs(line);
            if (f[0] == "stream") {
                Stream s;
                s.name = f.at(1);
                s.entity = f.at(2);
                streams.push_back(s);
            } else if (f[0] == "frame") {
                if (f.size() < 4 || (f.size() - 4) % 3 != 0) {
                    throw std::runtime_error("malformed frame line");
                }
                Stream* s = nullptr;
                for (auto& c : streams) {
                    if (c.name == f[1]) {
                        s = &c;
                    }
                }
                if (s == nullptr) {
                    throw std::runtime_error("frame of undeclared stream " + f[1]);
                }
                esgm::StampedFrame sf;
                sf.position = s->frames.size();
                sf.stamp = std::stoll(f[2]);
                sf.frame.name = f[3].c_str();
                CORBA::ULong pairs = static_cast<CORBA::ULong>((f.size() - 4) / 3);
                sf.frame.attributes.length(pairs);
                for (CORBA::ULong i = 0; i < pairs; i++) {
                    std::size_t k = 4 + 3 * i;
                    sf.frame.attributes[i].attribute = f[k].c_str();
                    sf.frame.attributes[i].value = parse_value(f[k + 1], f[k + 2]);
                }
                s->frames.push_back(sf);
            }
            // "application" lines are for the learning side's tests only.
        } catch (const std::exception& e) {
            std::ostringstream m;
            m << file << " line " << n << ": " << e.what();
            throw std::runtime_error(m.str());
        }
    }
    return streams;
}

class Peer : public POA_esgm::EntityStructureGenerationModule {
public:
    explicit Peer(std::vector<Stream> streams) : streams_(std::move(streams)) {}

    esgm::StreamInfoSeq* list_streams() override {
        esgm::StreamInfoSeq_var out = new esgm::StreamInfoSeq;
        out->length(static_cast<CORBA::ULong>(streams_.size()));
        for (CORBA::ULong i = 0; i < streams_.size(); i++) {
            out[i].name = streams_[i].name.c_str();
            out[i].entity = streams_[i].entity.c_str();
            out[i].next = streams_[i].frames.size();
        }
        return out._retn();
    }

    esgm::PullResult* pull(const char* stream, CORBA::ULongLong from, CORBA::ULong max_frames) override {
        for (const Stream& s : streams_) {
            if (s.name != stream) {
                continue;
            }
            CORBA::ULongLong n = s.frames.size();
            CORBA::ULongLong limit = max_frames == 0 ? 10000 : max_frames;
            CORBA::ULongLong begin = from < n ? from : n;
            CORBA::ULongLong end = begin + limit < n ? begin + limit : n;
            esgm::PullResult_var r = new esgm::PullResult;
            r->first_held = 0;
            r->next = end > from ? end : from;
            r->frames.length(static_cast<CORBA::ULong>(end - begin));
            for (CORBA::ULongLong k = begin; k < end; k++) {
                r->frames[static_cast<CORBA::ULong>(k - begin)] = s.frames[k];
            }
            return r._retn();
        }
        throw esgm::UnknownStream(stream);
    }

    esgm::TimeStamp current_time() override {
        return INT64_MAX;
    }

private:
    std::vector<Stream> streams_;
};

}  // namespace

int main(int argc, char** argv) {
    try {
        CORBA::ORB_var orb = CORBA::ORB_init(argc, argv);
        if (argc != 2) {
            std::cerr << "usage: esgm_peer <script file> -ORBendPoint giop:tcp:127.0.0.1:<port>" << std::endl;
            return 2;
        }
        Peer* peer = new Peer(read_script(argv[1]));
        // The INS POA gives the object the plain key "ESGM", so corbaloc::host:port/ESGM finds it.
        CORBA::Object_var obj = orb->resolve_initial_references("omniINSPOA");
        PortableServer::POA_var poa = PortableServer::POA::_narrow(obj);
        PortableServer::ObjectId_var oid = PortableServer::string_to_ObjectId("ESGM");
        poa->activate_object_with_id(oid, peer);
        peer->_remove_ref();
        PortableServer::POAManager_var manager = poa->the_POAManager();
        manager->activate();
        std::cout << "READY" << std::endl;
        orb->run();
        orb->destroy();
    } catch (const CORBA::Exception& e) {
        std::cerr << "esgm_peer: CORBA exception " << e._name() << std::endl;
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "esgm_peer: " << e.what() << std::endl;
        return 1;
    }
    return 0;
}
