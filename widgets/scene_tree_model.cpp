#include "widgets/scene_tree_model.h"

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace sinergia::widgets {
namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

SceneTreeModel::Node* SceneTreeModel::Node::add(const QString& n, const QString& d, const QString& k)
{
    auto node = std::make_unique<Node>();
    node->name = n;
    node->detail = d;
    node->key = k;
    node->parent = this;
    node->row = int(children.size());
    children.push_back(std::move(node));
    return children.back().get();
}

SceneTreeModel::SceneTreeModel(QObject* parent) : QAbstractItemModel(parent), m_root(std::make_unique<Node>()) {}

SceneTreeModel::~SceneTreeModel() = default;

void SceneTreeModel::setScene(const scene::Scene* scene)
{
    beginResetModel();
    m_root = std::make_unique<Node>();
    if (scene) {
        Node* robots = m_root->add(tr("Robots"), QString::number(scene->robots().size()), {});
        for (const auto& r : scene->robots()) {
            const QString name = qs(r.name);
            Node* robot = robots->add(name, qs(r.model->name()), name);
            Node* links = robot->add(tr("Links"), QString::number(r.model->links().size()), name);
            for (const auto& l : r.model->links())
                links->add(qs(l.name), tr("%1 collision shapes").arg(l.collisions.size()), name + "/" + qs(l.name));
            Node* joints = robot->add(tr("Joints"), QString::number(r.model->dofCount()), name);
            for (const auto& j : r.model->joints()) {
                if (j.dofIndex < 0) continue;
                const auto& childLink = r.model->links()[size_t(j.childLink)];
                joints->add(qs(j.name), QString("%1 [%2, %3]").arg(model::jointTypeName(j.type)).arg(j.limits.lower, 0, 'f', 3).arg(j.limits.upper, 0, 'f', 3),
                            name + "/" + qs(childLink.name));
            }
        }
        Node* obstacles = m_root->add(tr("Obstacles"), QString::number(scene->obstacles().size()), {});
        for (const auto& b : scene->obstacles()) obstacles->add(qs(b.name), geometry::shapeKindName(b.shape.shape.kind), qs(b.name));
        Node* objects = m_root->add(tr("Objects"), QString::number(scene->objects().size()), {});
        for (const auto& b : scene->objects()) objects->add(qs(b.name), geometry::shapeKindName(b.shape.shape.kind), qs(b.name));
        Node* tasks = m_root->add(tr("Tasks"), QString::number(scene->tasks().size()), {});
        for (const auto& t : scene->tasks()) tasks->add(qs(t.name), tr("%1 objects").arg(t.objects.size()), {});
    }
    endResetModel();
}

SceneTreeModel::Node* SceneTreeModel::nodeOf(const QModelIndex& index) const
{
    return index.isValid() ? static_cast<Node*>(index.internalPointer()) : m_root.get();
}

QModelIndex SceneTreeModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column < 0 || column >= 2 || (parent.isValid() && parent.column() != 0)) return {};
    const Node* p = nodeOf(parent);
    if (row < 0 || row >= int(p->children.size())) return {};
    return createIndex(row, column, p->children[size_t(row)].get());
}

QModelIndex SceneTreeModel::parent(const QModelIndex& child) const
{
    if (!child.isValid()) return {};
    const Node* p = nodeOf(child)->parent;
    if (!p || p == m_root.get()) return {};
    return createIndex(p->row, 0, const_cast<Node*>(p));
}

int SceneTreeModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() && parent.column() != 0) return 0;
    return int(nodeOf(parent)->children.size());
}

int SceneTreeModel::columnCount(const QModelIndex&) const { return 2; }

QVariant SceneTreeModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid()) return {};
    const Node* n = nodeOf(index);
    if (role == Qt::DisplayRole) return index.column() == 0 ? n->name : n->detail;
    if (role == Qt::UserRole) return n->key;
    return {};
}

QVariant SceneTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    return section == 0 ? tr("Name") : tr("Details");
}

}  // namespace sinergia::widgets
